//! Reading back the particle VTU files this crate writes ([`super::render_vtu`]), in either
//! encoding: for post-processing in Rust and for the tests that check what a run wrote.

/// One `DataArray` of a VTU file.
#[derive(Clone, Debug, PartialEq)]
pub struct VtuArray {
    /// Its `Name`.
    pub name: String,
    /// The section it is in: `PointData`, `Points` or `Cells`.
    pub section: String,
    /// Its VTK `type` (`Float64`, `UInt8`, `UInt32`, `Int64`).
    pub vtk_type: String,
    /// Values per point (3 for vectors).
    pub components: usize,
    /// The values, point by point and component by component, as `f64` (exact for every type
    /// this crate writes: integers below 2^53).
    pub values: Vec<f64>,
}

/// A VTU file's one piece.
#[derive(Clone, Debug, PartialEq)]
pub struct VtuFile {
    /// `NumberOfPoints`.
    pub points: usize,
    /// `NumberOfCells`.
    pub cells: usize,
    /// Every `DataArray`, in file order.
    pub arrays: Vec<VtuArray>,
}

impl VtuFile {
    /// The array named `name`, if any.
    pub fn array(&self, name: &str) -> Option<&VtuArray> {
        self.arrays.iter().find(|a| a.name == name)
    }
}

/// Parses a VTU file of one piece with ASCII or raw appended arrays (`header_type="UInt64"`).
/// An error says what is wrong: not XML, a missing attribute, an array whose length does not
/// match the points or whose block runs past the end of the file.
pub fn read_vtu(bytes: &[u8]) -> Result<VtuFile, String> {
    const APPENDED: &[u8] = b"<AppendedData";
    let (xml_bytes, raw) = match find(bytes, APPENDED) {
        Some(at) => {
            let rest = &bytes[at..];
            let start = find(rest, b"_").ok_or("AppendedData without its '_' marker")? + 1;
            (&bytes[..at], Some(&rest[start..]))
        }
        None => (bytes, None),
    };
    let mut xml = std::str::from_utf8(xml_bytes)
        .map_err(|e| format!("the XML part is not UTF-8: {e}"))?
        .to_string();
    if raw.is_some() {
        xml.push_str("</VTKFile>");
    }
    let doc = roxmltree::Document::parse(&xml).map_err(|e| format!("not XML: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "VTKFile" || root.attribute("type") != Some("UnstructuredGrid") {
        return Err("not a VTKFile of type UnstructuredGrid".into());
    }
    if raw.is_some() && root.attribute("header_type") != Some("UInt64") {
        return Err("appended data needs header_type=\"UInt64\"".into());
    }
    let piece = doc
        .descendants()
        .find(|n| n.has_tag_name("Piece"))
        .ok_or("no Piece")?;
    let count = |attr: &str| -> Result<usize, String> {
        piece
            .attribute(attr)
            .ok_or(format!("Piece has no {attr}"))?
            .parse()
            .map_err(|e| format!("Piece {attr}: {e}"))
    };
    let (points, cells) = (count("NumberOfPoints")?, count("NumberOfCells")?);
    let mut arrays = Vec::new();
    for node in doc.descendants().filter(|n| n.has_tag_name("DataArray")) {
        let attr = |a: &str| node.attribute(a).ok_or(format!("a DataArray has no {a}"));
        let name = attr("Name")?.to_string();
        let vtk_type = attr("type")?.to_string();
        let components: usize = match node.attribute("NumberOfComponents") {
            Some(c) => c
                .parse()
                .map_err(|e| format!("{name}: NumberOfComponents: {e}"))?,
            None => 1,
        };
        let values = match attr("format")? {
            "ascii" => node
                .text()
                .unwrap_or("")
                .split_whitespace()
                .map(|v| v.parse().map_err(|_| format!("{name}: `{v}` is not a number")))
                .collect::<Result<Vec<f64>, String>>()?,
            "appended" => {
                let raw = raw.ok_or(format!("{name} is appended but the file has no AppendedData"))?;
                let offset: usize = attr("offset")?
                    .parse()
                    .map_err(|e| format!("{name}: offset: {e}"))?;
                decode_block(raw, offset, &vtk_type).map_err(|e| format!("{name}: {e}"))?
            }
            other => return Err(format!("{name}: format `{other}` is not read here")),
        };
        let section = node
            .parent_element()
            .map_or(String::new(), |p| p.tag_name().name().to_string());
        if section != "Cells" && values.len() != points * components {
            return Err(format!(
                "{name}: {} values for {points} points of {components} components",
                values.len()
            ));
        }
        arrays.push(VtuArray {
            name,
            section,
            vtk_type,
            components,
            values,
        });
    }
    Ok(VtuFile {
        points,
        cells,
        arrays,
    })
}

/// The values of the raw block at `offset`: a little-endian `UInt64` byte count, then the
/// values of `vtk_type`.
fn decode_block(raw: &[u8], offset: usize, vtk_type: &str) -> Result<Vec<f64>, String> {
    let header = raw
        .get(offset..offset + 8)
        .ok_or("its block starts past the end of the file")?;
    let len = u64::from_le_bytes(header.try_into().map_err(|_| "a short header")?) as usize;
    let body = raw
        .get(offset + 8..(offset + 8).saturating_add(len))
        .ok_or("its block runs past the end of the file")?;
    let width = match vtk_type {
        "Float64" | "Int64" => 8,
        "UInt32" => 4,
        "UInt8" => 1,
        other => return Err(format!("type {other} is not read here")),
    };
    if len % width != 0 {
        return Err(format!("{len} bytes is not a whole number of {vtk_type} values"));
    }
    Ok(body
        .chunks_exact(width)
        .map(|c| match vtk_type {
            "Float64" => f64::from_le_bytes(c.try_into().unwrap_or([0; 8])),
            "Int64" => i64::from_le_bytes(c.try_into().unwrap_or([0; 8])) as f64,
            "UInt32" => u32::from_le_bytes(c.try_into().unwrap_or([0; 4])) as f64,
            _ => c[0] as f64,
        })
        .collect())
}

/// The first position of `needle` in `hay`.
fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::output::render_vtu;
    use sph_solver::case::VtuEncoding;
    use sph_solver::Snapshot;

    /// Three particles with values that text would round: `0.1 + 0.2`, the smallest normal
    /// `f64`, `-0.0`, a large id.
    fn snapshot() -> Snapshot {
        Snapshot {
            time: 0.5,
            pos: vec![
                [0.1 + 0.2, 1.0 / 3.0, 0.0],
                [f64::MIN_POSITIVE, -0.0, 2.5],
                [1e300, -7.25, 1e-7],
            ],
            vel: vec![
                [1.0, -2.0, 0.0],
                [0.0, 0.0, 0.0],
                [std::f64::consts::PI, 1e-17, -1.0],
            ],
            rho: vec![1000.0 + 1e-9, 999.999_999_7, 1234.5],
            press: vec![-0.0, 98_100.000_000_1, 3.0e5],
            kind: vec![0, 1, 0],
            id: vec![0, 4_000_000_000, 7],
            kernel_sum: vec![1.0, 2.0, 3.0],
        }
    }

    #[test]
    fn binary_files_read_back_to_the_bit() {
        let s = snapshot();
        let v = read_vtu(&render_vtu(&s, VtuEncoding::Binary)).unwrap();
        assert_eq!((v.points, v.cells), (3, 3));
        let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        let flat = |x: &[[f64; 3]]| x.iter().flatten().copied().collect::<Vec<f64>>();
        assert_eq!(bits(&v.array("Points").unwrap().values), bits(&flat(&s.pos)));
        assert_eq!(bits(&v.array("Velocity").unwrap().values), bits(&flat(&s.vel)));
        assert_eq!(bits(&v.array("Density").unwrap().values), bits(&s.rho));
        assert_eq!(bits(&v.array("Pressure").unwrap().values), bits(&s.press));
        assert_eq!(v.array("Id").unwrap().values, vec![0.0, 4e9, 7.0]);
        assert_eq!(v.array("Kind").unwrap().values, vec![0.0, 1.0, 0.0]);
        assert_eq!(v.array("connectivity").unwrap().values, vec![0.0, 1.0, 2.0]);
        assert_eq!(v.array("offsets").unwrap().values, vec![1.0, 2.0, 3.0]);
        assert_eq!(v.array("types").unwrap().values, vec![1.0; 3]);
        assert_eq!(v.array("Points").unwrap().section, "Points");
        assert_eq!(v.array("Density").unwrap().section, "PointData");
    }

    #[test]
    fn ascii_files_read_back_to_ten_digits() {
        let s = snapshot();
        let v = read_vtu(&render_vtu(&s, VtuEncoding::Ascii)).unwrap();
        let rho = &v.array("Density").unwrap().values;
        for (x, y) in s.rho.iter().zip(rho) {
            assert!((x - y).abs() <= 5e-10 * x.abs(), "{x} against {y}");
        }
        // 999.9999997 has 10 digits: it survives the text
        assert_eq!(rho[1], 999.999_999_7);
        assert_eq!(v.array("Id").unwrap().values, vec![0.0, 4e9, 7.0]);
    }

    #[test]
    fn an_empty_snapshot_is_a_valid_file_in_both_encodings() {
        let s = Snapshot {
            time: 0.0,
            pos: vec![],
            vel: vec![],
            rho: vec![],
            press: vec![],
            kind: vec![],
            id: vec![],
            kernel_sum: vec![],
        };
        for e in [VtuEncoding::Binary, VtuEncoding::Ascii] {
            let v = read_vtu(&render_vtu(&s, e)).unwrap();
            assert_eq!(v.points, 0);
            assert!(v.arrays.iter().all(|a| a.values.is_empty()));
        }
    }

    #[test]
    fn a_cut_or_damaged_file_is_an_error_not_a_panic() {
        let whole = render_vtu(&snapshot(), VtuEncoding::Binary);
        // every cut of the file, and every byte of its XML changed, reads as an error or (where
        // the change is harmless) a file; none panics
        for len in 0..whole.len() {
            let _ = read_vtu(&whole[..len]);
        }
        let xml_end = whole.windows(13).position(|w| w == b"<AppendedData").unwrap();
        for at in 0..xml_end {
            let mut bad = whole.clone();
            bad[at] = b'9';
            let _ = read_vtu(&bad);
        }
        // a cut inside the last array's block is reported
        let cut = read_vtu(&whole[..whole.len() - 40]).unwrap_err();
        assert!(cut.contains("past the end"), "{cut}");
    }
}
