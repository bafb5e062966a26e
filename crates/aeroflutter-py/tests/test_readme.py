"""The README's Python block runs as written (in a fresh directory), and its
install line names what the block needs."""

import re
import runpy

from conftest import ROOT


def readme_blocks(kind: str) -> list[str]:
    text = (ROOT / "README.md").read_text()
    return re.findall(rf"```{kind}\n(.*?)```", text, flags=re.S)


def test_readme_python_block_runs_verbatim(tmp_path, monkeypatch, capsys):
    blocks = readme_blocks("python")
    assert len(blocks) == 1, "the README has one Python block"
    script = tmp_path / "readme_block.py"
    script.write_text(blocks[0])
    monkeypatch.chdir(tmp_path)
    namespace = runpy.run_path(str(script))
    printed = capsys.readouterr().out.split()
    # The trend of the 10-element Table 1 run and its eigen flutter speed
    # with the error bar: V_F within 1 % of Theodorsen's 2.0907.
    assert printed[0] in ("decaying", "growing", "steady", "at rest")
    result = namespace["result"]
    assert abs(result.flutter_speed / 2.0907 - 1) < 0.01
    assert abs(result.extrapolated_flutter_speed / 2.0907 - 1) < 0.002
    assert len(namespace["frame"]) == len(namespace["run"].history["alpha"])


def test_readme_install_line_names_what_the_block_imports():
    install = [
        line for block in readme_blocks("sh") for line in block.splitlines() if "pip install" in line
    ]
    assert install, "an install line"
    code = readme_blocks("python")[0]
    if "to_pandas" in code:
        assert any("pandas" in line for line in install), install
