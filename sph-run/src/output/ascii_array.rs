//! The ASCII `DataArray` writers of the VTU files: reals with 10 significant digits, eight values
//! (or one vector) to a line.

use std::io::{self, Write};

/// A `Float64` array of 3-component vectors, one to a line.
pub(super) fn vector_array(
    out: &mut dyn Write,
    name: &str,
    v: impl Iterator<Item = [f64; 3]>,
) -> io::Result<()> {
    writeln!(
        out,
        "        <DataArray type=\"Float64\" Name=\"{name}\" NumberOfComponents=\"3\" format=\"ascii\">"
    )?;
    for p in v {
        writeln!(out, "          {:.9e} {:.9e} {:.9e}", p[0], p[1], p[2])?;
    }
    out.write_all(b"        </DataArray>\n")
}

/// A one-component array of VTK type `ty`, its values already formatted.
pub(super) fn scalar_array(
    out: &mut dyn Write,
    name: &str,
    ty: &str,
    values: impl Iterator<Item = String>,
) -> io::Result<()> {
    writeln!(
        out,
        "        <DataArray type=\"{ty}\" Name=\"{name}\" format=\"ascii\">"
    )?;
    let mut line = String::new();
    for (i, v) in values.enumerate() {
        if i % 8 == 0 {
            if !line.is_empty() {
                writeln!(out, "          {line}")?;
            }
            line.clear();
        } else {
            line.push(' ');
        }
        line.push_str(&v);
    }
    if !line.is_empty() {
        writeln!(out, "          {line}")?;
    }
    out.write_all(b"        </DataArray>\n")
}
