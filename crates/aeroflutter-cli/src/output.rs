//! Writers for files that Python and MATLAB open directly (csv, npz, json,
//! toml). Every file is written under a temporary name in its directory
//! and renamed into place, so a final name never holds a partial file.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Produces the file `path` atomically: `make` writes a temporary file in
/// the same directory (named `.NAME.PID.tmp.EXT`, so that writers that go
/// by the extension still recognise it), which is renamed into place on
/// success and removed on failure.
pub fn write_via_temp(path: &Path, make: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .context("output path has no file name")?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("tmp");
    let tmp: PathBuf = dir.join(format!(".{name}.{}.tmp.{ext}", std::process::id()));
    let result = make(&tmp).and_then(|()| Ok(std::fs::rename(&tmp, path)?));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.with_context(|| format!("cannot write {}", path.display()))
}

/// Writes `bytes` to `path` atomically (temporary file, synced, renamed:
/// [`aeroflutter::study::write_atomic`]).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    aeroflutter::study::write_atomic(path, bytes)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// Writes `document` as pretty JSON to `path` atomically, its keys in
/// alphabetical order at every level (as `serde_json::Value` has them:
/// the same file whether the document is a typed struct or a value).
pub fn write_json(path: &Path, document: &impl serde::Serialize) -> Result<()> {
    let value = serde_json::to_value(document).context("json")?;
    write_atomic(
        path,
        serde_json::to_string_pretty(&value)
            .context("json")?
            .as_bytes(),
    )
}

/// One named column of a table.
pub enum Column<'a> {
    /// Floating-point values.
    Float(&'a [f64]),
    /// Integer values.
    Int(Vec<i64>),
    /// Short labels.
    Text(Vec<&'static str>),
}

impl Column<'_> {
    fn len(&self) -> usize {
        match self {
            Column::Float(v) => v.len(),
            Column::Int(v) => v.len(),
            Column::Text(v) => v.len(),
        }
    }
}

/// A CSV table with a header row (the `csv` crate); floats in shortest
/// round-trip form.
pub fn csv(columns: &[(&str, Column<'_>)]) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let names: Vec<&str> = columns.iter().map(|(n, _)| *n).collect();
    // Writing to memory cannot fail.
    w.write_record(&names).expect("in-memory CSV");
    let rows = columns.iter().map(|(_, c)| c.len()).min().unwrap_or(0);
    let mut record: Vec<String> = Vec::with_capacity(columns.len());
    for i in 0..rows {
        record.clear();
        for (_, c) in columns {
            record.push(match c {
                Column::Float(v) => format!("{:?}", v[i]),
                Column::Int(v) => v[i].to_string(),
                Column::Text(v) => v[i].to_string(),
            });
        }
        w.write_record(&record).expect("in-memory CSV");
    }
    w.into_inner().expect("in-memory CSV")
}

/// A NumPy `.npy` array (the `npyz` crate) of little-endian f64 (`<f8`) or
/// i64 (`<i8`) values with the given shape (C order).
fn npy(shape: &[usize], data: NpyData<'_>) -> Result<Vec<u8>> {
    match data {
        NpyData::F64(v) => npy_of(shape, v),
        NpyData::I64(v) => npy_of(shape, v),
    }
}

fn npy_of<T: npyz::AutoSerialize + Copy>(shape: &[usize], values: &[T]) -> Result<Vec<u8>> {
    use npyz::WriterBuilder;
    let shape: Vec<u64> = shape.iter().map(|&n| n as u64).collect();
    let mut out = Vec::new();
    let mut w = npyz::WriteOptions::new()
        .default_dtype()
        .shape(&shape)
        .writer(&mut out)
        .begin_nd()?;
    w.extend(values.iter().copied())?;
    w.finish()?;
    Ok(out)
}

/// Data of one npz member.
pub enum NpyData<'a> {
    /// f64 values.
    F64(&'a [f64]),
    /// i64 values.
    I64(&'a [i64]),
}

/// A NumPy `.npz` archive (uncompressed zip of `.npy` members), as
/// `numpy.load` and MATLAB's npy readers open it.
pub fn npz(members: &[(&str, Vec<usize>, NpyData<'_>)]) -> Result<Vec<u8>> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut zip = zip::ZipWriter::new(&mut buf);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored)
            .large_file(false);
        for (name, shape, data) in members {
            let data = match data {
                NpyData::F64(v) => NpyData::F64(v),
                NpyData::I64(v) => NpyData::I64(v),
            };
            zip.start_file(format!("{name}.npy"), opts)?;
            zip.write_all(&npy(shape, data)?)?;
        }
        zip.finish()?;
    }
    Ok(buf.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npy_header_is_aligned_and_parsable() {
        let a = npy(&[3], NpyData::F64(&[1.0, 2.0, 3.5])).unwrap();
        assert_eq!(&a[..6], b"\x93NUMPY");
        let hlen = u16::from_le_bytes([a[8], a[9]]) as usize;
        assert_eq!((10 + hlen) % 64, 0);
        let header = std::str::from_utf8(&a[10..10 + hlen]).unwrap();
        assert!(
            header.contains("'shape': (3,") && header.ends_with('\n'),
            "{header}"
        );
        assert_eq!(a.len(), 10 + hlen + 24);
        assert_eq!(
            f64::from_le_bytes(a[10 + hlen + 16..].try_into().unwrap()),
            3.5
        );
    }

    #[test]
    fn csv_round_trips_floats() {
        let x = [0.1, 1e-17, -3.0];
        let text = String::from_utf8(csv(&[
            ("step", Column::Int(vec![0, 1, 2])),
            ("x", Column::Float(&x)),
        ]))
        .unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "step,x");
        assert_eq!(lines[2], "1,1e-17");
        let back: f64 = lines[1].split(',').nth(1).unwrap().parse().unwrap();
        assert_eq!(back, 0.1);
    }
}
