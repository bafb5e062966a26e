"""The package's surface as a newcomer meets it: a clean namespace, result
attributes that tab completion sees, a misspelt key answered with the
nearest valid one."""

import pytest

import aeroflutter as af


def test_dir_shows_the_public_names_only():
    names = dir(af)
    assert names == sorted(af.__all__)
    for private in ("np", "os", "sys", "Any", "Callable", "warnings", "_native"):
        assert private not in names
    for public in ("Case", "simulate", "flutter", "InputError", "UnknownKeyError"):
        assert public in names
        assert hasattr(af, public)


def test_a_misspelt_key_raises_input_error_with_the_suggestion():
    case = af.Case.table1()
    with pytest.raises(af.InputError) as caught:
        case["section.mass_ration"]
    message = str(caught.value)
    assert "section.mass_ration" in message
    assert "did you mean `section.mass_ratio`?" in message
    assert isinstance(caught.value, KeyError)  # a KeyError too, for mapping code
    assert caught.value.problems == [message]
    assert case["section.mass_ratio"] == 20.0


def test_flutter_result_attributes_are_visible(capsys):
    result = af.flutter({"aero.elements": 10}, method="eigen", progress=True)[0]
    # The eigen method's progress counts eigen analyses, not damping runs.
    progress = capsys.readouterr().err
    assert "eigen analyses" in progress and "damping runs" not in progress, progress
    names = dir(result)
    for attr in ("flutter_speed", "flutter_frequency", "estimated_error", "converged", "elements_needed"):
        assert attr in names
        assert attr in af.FlutterResult.__annotations__
    assert 2.0 < result.flutter_speed < 2.2
