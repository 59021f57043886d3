//! VTK unstructured-grid files (`.vtu`, XML) of the particles, which ParaView opens: binary
//! (the default) or ASCII, as the case's `output: (vtu: ...)` says.
//!
//! - **Binary**: every array in one raw appended block after the XML
//!   (`<AppendedData encoding="raw">`), each preceded by its length in bytes as a little-endian
//!   `UInt64` (`header_type="UInt64"`); each `DataArray` names its block by `offset`, the byte
//!   position of its length within the block. The values are the solver's own, bit for bit.
//! - **ASCII**: every value as text in its `DataArray`, reals with 10 significant digits
//!   (rounded: not the solver's values to the bit).

use super::ascii_array::{scalar_array, vector_array};
use sph_solver::case::VtuEncoding;
use sph_solver::Snapshot;
use std::fmt::Write;

/// One point-data or geometry array of the file: its VTK type, components and values.
enum Values<'a> {
    /// `Float64`, `N` x 3 (positions and velocities, 2D padded with z = 0).
    Vec3(&'a [[f64; 3]]),
    /// `Float64`, one per point.
    F64(&'a [f64]),
    /// `UInt8`, one per point.
    U8(&'a [u8]),
    /// `UInt32`, one per point.
    U32(&'a [u32]),
    /// `Int64` `0..n` (connectivity) or `1..=n` (offsets): one vertex cell per particle.
    Count { n: usize, from: i64 },
    /// `UInt8` `1` (`VTK_VERTEX`) `n` times.
    Vertex(usize),
}

impl Values<'_> {
    fn vtk_type(&self) -> &'static str {
        match self {
            Values::Vec3(_) | Values::F64(_) => "Float64",
            Values::U8(_) | Values::Vertex(_) => "UInt8",
            Values::U32(_) => "UInt32",
            Values::Count { .. } => "Int64",
        }
    }

    fn components(&self) -> usize {
        match self {
            Values::Vec3(_) => 3,
            _ => 1,
        }
    }

    /// Bytes of the raw values.
    fn byte_len(&self) -> usize {
        match self {
            Values::Vec3(v) => v.len() * 24,
            Values::F64(v) => v.len() * 8,
            Values::U8(v) => v.len(),
            Values::U32(v) => v.len() * 4,
            Values::Count { n, .. } => n * 8,
            Values::Vertex(n) => *n,
        }
    }

    /// Appends the raw little-endian values to `out`.
    fn write_raw(&self, out: &mut Vec<u8>) {
        match self {
            Values::Vec3(v) => v
                .iter()
                .flatten()
                .for_each(|x| out.extend_from_slice(&x.to_le_bytes())),
            Values::F64(v) => v.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes())),
            Values::U8(v) => out.extend_from_slice(v),
            Values::U32(v) => v.iter().for_each(|x| out.extend_from_slice(&x.to_le_bytes())),
            Values::Count { n, from } => {
                (0..*n as i64).for_each(|i| out.extend_from_slice(&(from + i).to_le_bytes()))
            }
            Values::Vertex(n) => out.resize(out.len() + n, 1),
        }
    }

    /// Appends the array `name` as ASCII text (see [`super::ascii_array`]).
    fn write_ascii(&self, out: &mut String, name: &str) {
        let ty = self.vtk_type();
        let text = |x: &dyn std::fmt::Display| x.to_string();
        match self {
            Values::Vec3(v) => vector_array(out, name, v),
            Values::F64(v) => scalar_array(out, name, ty, v.iter().map(|x| format!("{x:.9e}"))),
            Values::U8(v) => scalar_array(out, name, ty, v.iter().map(|x| text(x))),
            Values::U32(v) => scalar_array(out, name, ty, v.iter().map(|x| text(x))),
            Values::Count { n, from } => {
                scalar_array(out, name, ty, (0..*n as i64).map(|i| text(&(from + i))))
            }
            Values::Vertex(n) => scalar_array(out, name, ty, (0..*n).map(|_| "1".to_string())),
        }
    }
}

/// Bytes a particle takes in a binary file: positions and velocities 24 each; density, pressure,
/// kernel-sum density, connectivity and offset 8 each; id 4; kind and cell type 1 each (the file
/// adds its XML and 8 bytes of length a array).
pub const BINARY_BYTES_PER_PARTICLE: usize = 94;

/// The arrays of a snapshot's file, by section: point data (`Velocity`, `Density`, `Pressure`,
/// `Kind`, `Id` and, where every particle has one, `KernelSumDensity`), then `Points`, then the
/// cells.
fn arrays(s: &Snapshot) -> [Vec<(&'static str, Values<'_>)>; 3] {
    let n = s.pos.len();
    let mut point_data = vec![
        ("Velocity", Values::Vec3(&s.vel)),
        ("Density", Values::F64(&s.rho)),
        ("Pressure", Values::F64(&s.press)),
        ("Kind", Values::U8(&s.kind)),
        ("Id", Values::U32(&s.id)),
    ];
    if s.kernel_sum.len() == n {
        point_data.push(("KernelSumDensity", Values::F64(&s.kernel_sum)));
    }
    [
        point_data,
        vec![("Points", Values::Vec3(&s.pos))],
        vec![
            ("connectivity", Values::Count { n, from: 0 }),
            ("offsets", Values::Count { n, from: 1 }),
            ("types", Values::Vertex(n)),
        ],
    ]
}

/// Renders a snapshot as a VTK XML UnstructuredGrid with one vertex cell per particle and the
/// point data `Velocity` (3 components), `Density`, `Pressure`, `Kind` (0 fluid, 1 wall), `Id`
/// and, where the snapshot has them for every particle, `KernelSumDensity` (`sum_b m_b W_ab`,
/// [`sph_solver::Core::kernel_sum_densities`]), in the given encoding (see the module).
pub fn render_vtu(s: &Snapshot, encoding: VtuEncoding) -> Vec<u8> {
    let n = s.pos.len();
    let sections = arrays(s);
    let binary = encoding == VtuEncoding::Binary;
    let raw_len: usize = sections.iter().flatten().map(|(_, v)| 8 + v.byte_len()).sum();
    let mut xml = String::with_capacity(if binary { 2048 } else { n * 160 + 2048 });
    xml.push_str("<?xml version=\"1.0\"?>\n");
    // the `UInt64` length headers need the format's version 1.0; ASCII files keep 0.1
    xml.push_str(if binary {
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    } else {
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    });
    xml.push_str("  <UnstructuredGrid>\n");
    let _ = writeln!(xml, "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">");
    let mut offset = 0usize;
    let tags = [
        "PointData Scalars=\"Density\" Vectors=\"Velocity\"",
        "Points",
        "Cells",
    ];
    for (tag, arrays) in tags.iter().zip(&sections) {
        let _ = writeln!(xml, "      <{tag}>");
        for (name, values) in arrays {
            if !binary {
                values.write_ascii(&mut xml, name);
                continue;
            }
            let _ = write!(
                xml,
                "        <DataArray type=\"{}\" Name=\"{name}\"",
                values.vtk_type()
            );
            if values.components() > 1 {
                let _ = write!(xml, " NumberOfComponents=\"{}\"", values.components());
            }
            let _ = writeln!(xml, " format=\"appended\" offset=\"{offset}\"/>");
            offset += 8 + values.byte_len();
        }
        let closing = tag.split(' ').next().unwrap_or(tag);
        let _ = writeln!(xml, "      </{closing}>");
    }
    xml.push_str("    </Piece>\n  </UnstructuredGrid>\n");
    if !binary {
        xml.push_str("</VTKFile>\n");
        return xml.into_bytes();
    }
    xml.push_str("  <AppendedData encoding=\"raw\">\n   _");
    let mut out = xml.into_bytes();
    out.reserve(raw_len + 64);
    for (_, values) in sections.iter().flatten() {
        out.extend_from_slice(&(values.byte_len() as u64).to_le_bytes());
        values.write_raw(&mut out);
    }
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn particles(n: usize) -> Snapshot {
        Snapshot {
            time: 0.0,
            pos: vec![[0.5; 3]; n],
            vel: vec![[1.0; 3]; n],
            rho: vec![1000.0; n],
            press: vec![0.0; n],
            kind: vec![0; n],
            id: (0..n as u32).collect(),
            kernel_sum: vec![1000.0; n],
        }
    }

    /// The appended block of a binary file holds [`BINARY_BYTES_PER_PARTICLE`] a particle plus
    /// the ten arrays' 8-byte lengths.
    #[test]
    fn a_binary_particle_takes_the_stated_bytes() {
        for n in [0, 1, 7, 1000] {
            let bytes = render_vtu(&particles(n), VtuEncoding::Binary);
            let data = bytes.windows(13).position(|w| w == b"<AppendedData").unwrap();
            let start = data + bytes[data..].iter().position(|&b| b == b'_').unwrap() + 1;
            let end = bytes.len() - b"\n  </AppendedData>\n</VTKFile>\n".len();
            assert_eq!(
                end - start,
                10 * 8 + n * BINARY_BYTES_PER_PARTICLE,
                "{n} particles"
            );
        }
    }
}
