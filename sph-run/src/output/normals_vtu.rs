//! The mDBC normals and ghost nodes of a case's wall particles as VTU files, for inspection in
//! ParaView (`sph check CASE --normals FILE.vtu`).
//!
//! Two files, both VTK XML UnstructuredGrid in ASCII like the snapshots ([`super::render_vtu`]):
//! - `FILE.vtu` ([`render_normals_vtu`]): one vertex cell per wall particle at its position `x_k`,
//!   with the point data `normal` (`n_k = x_g - x_k`, the vector to the ghost node; zero for a
//!   buried particle), `unit_normal` (`n_k / |n_k|`, zero when buried), `ghost` (`x_k + n_k`),
//!   `distance_to_surface` (`|n_k| / 2`: the ghost node is the mirror of `x_k` across the wall
//!   surface), `buried` (1 when no fluid can reach the particle) and `id` (the particle's id in
//!   the run's snapshots: walls are numbered after the fluid);
//! - `FILE-ghosts.vtu` ([`render_ghosts_vtu`]): for each particle with a ghost node, a line cell
//!   from `x_k` to `x_g` and a vertex cell at `x_g`, so the normals show as segments without a
//!   Glyph filter.

use super::ascii_array::{scalar_array, vector_array};
use super::{write_atomic, OutputError};
use sph_solver::case::BuiltParticles;
use std::io::Write;
use std::path::{Path, PathBuf};

/// VTK cell type of a single point.
const VTK_VERTEX: u8 = 1;
/// VTK cell type of a two-point segment.
const VTK_LINE: u8 = 3;

/// A buried particle has no ghost node: the builder gives it exactly the zero vector.
fn is_buried(n: &[f64; 3]) -> bool {
    n.iter().all(|&c| c == 0.0)
}

fn ghost_of(x: &[f64; 3], n: &[f64; 3]) -> [f64; 3] {
    [x[0] + n[0], x[1] + n[1], x[2] + n[2]]
}

fn length(n: &[f64; 3]) -> f64 {
    (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// Refuses particles whose normal list does not match the positions (one normal per wall particle).
fn check_lengths(p: &BuiltParticles) -> Result<(), OutputError> {
    if p.wall_normal.len() != p.wall_pos.len() {
        return Err(OutputError::Invalid(format!(
            "{} wall particles but {} normals: the normals were not computed for these walls",
            p.wall_pos.len(),
            p.wall_normal.len()
        )));
    }
    Ok(())
}

fn header(out: &mut Vec<u8>, points: usize, cells: usize) {
    out.extend_from_slice("<?xml version=\"1.0\"?>\n".as_bytes());
    out.extend_from_slice(
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n".as_bytes(),
    );
    out.extend_from_slice("  <UnstructuredGrid>\n".as_bytes());
    let _ = writeln!(
        out,
        "    <Piece NumberOfPoints=\"{points}\" NumberOfCells=\"{cells}\">"
    );
}

fn footer(out: &mut Vec<u8>) {
    out.extend_from_slice("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n".as_bytes());
}

/// Renders one vertex cell per wall particle with its normal, unit normal, ghost node, distance to
/// the wall surface, buried flag and id (see the module documentation).
pub fn render_normals_vtu(p: &BuiltParticles) -> Result<String, OutputError> {
    check_lengths(p)?;
    let n = p.wall_pos.len();
    let first_id = p.fluid_pos.len();
    let normal = &p.wall_normal;
    let unit: Vec<[f64; 3]> = normal
        .iter()
        .map(|v| {
            if is_buried(v) {
                [0.0; 3]
            } else {
                let l = length(v);
                [v[0] / l, v[1] / l, v[2] / l]
            }
        })
        .collect();
    let ghost: Vec<[f64; 3]> = p
        .wall_pos
        .iter()
        .zip(normal)
        .map(|(x, v)| ghost_of(x, v))
        .collect();
    let mut out = Vec::<u8>::with_capacity(n * 360 + 2048);
    header(&mut out, n, n);
    out.extend_from_slice(
        "      <PointData Scalars=\"distance_to_surface\" Vectors=\"normal\">\n".as_bytes(),
    );
    let _ = vector_array(&mut out, "normal", normal.iter().copied());
    let _ = vector_array(&mut out, "unit_normal", unit.iter().copied());
    let _ = vector_array(&mut out, "ghost", ghost.iter().copied());
    let _ = scalar_array(
        &mut out,
        "distance_to_surface",
        "Float64",
        normal.iter().map(|v| format!("{:.9e}", 0.5 * length(v))),
    );
    let _ = scalar_array(
        &mut out,
        "buried",
        "Int32",
        normal.iter().map(|v| u8::from(is_buried(v)).to_string()),
    );
    let _ = scalar_array(
        &mut out,
        "id",
        "UInt32",
        (0..n).map(|k| (first_id + k).to_string()),
    );
    out.extend_from_slice("      </PointData>\n".as_bytes());
    out.extend_from_slice("      <Points>\n".as_bytes());
    let _ = vector_array(&mut out, "Points", p.wall_pos.iter().copied());
    out.extend_from_slice("      </Points>\n".as_bytes());
    out.extend_from_slice("      <Cells>\n".as_bytes());
    let _ = scalar_array(&mut out, "connectivity", "Int64", (0..n).map(|i| i.to_string()));
    let _ = scalar_array(&mut out, "offsets", "Int64", (1..=n).map(|i| i.to_string()));
    let _ = scalar_array(&mut out, "types", "UInt8", (0..n).map(|_| VTK_VERTEX.to_string()));
    out.extend_from_slice("      </Cells>\n".as_bytes());
    footer(&mut out);
    // every byte written is ASCII
    Ok(String::from_utf8_lossy(&out).into_owned())
}

/// Renders the normals as segments: for each of the `m` wall particles with a ghost node, the
/// points `2i` (the particle, `kind` 0) and `2i + 1` (its ghost node, `kind` 1), a line cell
/// `[2i, 2i + 1]` (cells `0..m`) and a vertex cell at the ghost node (cells `m..2m`). Buried
/// particles are left out. Point data: `kind` and `id` (the wall particle's id, on both ends).
pub fn render_ghosts_vtu(p: &BuiltParticles) -> Result<String, OutputError> {
    check_lengths(p)?;
    let first_id = p.fluid_pos.len();
    let with_ghost: Vec<usize> = (0..p.wall_pos.len())
        .filter(|&k| !is_buried(&p.wall_normal[k]))
        .collect();
    let m = with_ghost.len();
    let mut points = Vec::with_capacity(2 * m);
    for &k in &with_ghost {
        points.push(p.wall_pos[k]);
        points.push(ghost_of(&p.wall_pos[k], &p.wall_normal[k]));
    }
    let mut out = Vec::<u8>::with_capacity(m * 200 + 2048);
    header(&mut out, 2 * m, 2 * m);
    out.extend_from_slice("      <PointData Scalars=\"kind\">\n".as_bytes());
    let _ = scalar_array(&mut out, "kind", "UInt8", (0..2 * m).map(|i| (i % 2).to_string()));
    let _ = scalar_array(
        &mut out,
        "id",
        "UInt32",
        with_ghost
            .iter()
            .flat_map(|&k| [first_id + k; 2])
            .map(|id| id.to_string()),
    );
    out.extend_from_slice("      </PointData>\n".as_bytes());
    out.extend_from_slice("      <Points>\n".as_bytes());
    let _ = vector_array(&mut out, "Points", points.iter().copied());
    out.extend_from_slice("      </Points>\n".as_bytes());
    out.extend_from_slice("      <Cells>\n".as_bytes());
    let lines = (0..2 * m).map(|i| i.to_string());
    let vertices = (0..m).map(|i| (2 * i + 1).to_string());
    let _ = scalar_array(&mut out, "connectivity", "Int64", lines.chain(vertices));
    let line_ends = (1..=m).map(|i| (2 * i).to_string());
    let vertex_ends = (1..=m).map(|i| (2 * m + i).to_string());
    let _ = scalar_array(&mut out, "offsets", "Int64", line_ends.chain(vertex_ends));
    let types = (0..2 * m).map(|i| if i < m { VTK_LINE } else { VTK_VERTEX }.to_string());
    let _ = scalar_array(&mut out, "types", "UInt8", types);
    out.extend_from_slice("      </Cells>\n".as_bytes());
    footer(&mut out);
    // every byte written is ASCII
    Ok(String::from_utf8_lossy(&out).into_owned())
}

/// The segments file next to `path`: `FILE.vtu` gives `FILE-ghosts.vtu`; a name without the
/// `.vtu` extension gets `-ghosts.vtu` appended.
pub fn ghosts_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let stem = match name.len().checked_sub(4) {
        Some(i) if name.is_char_boundary(i) && name[i..].eq_ignore_ascii_case(".vtu") => &name[..i],
        _ => &name[..],
    };
    path.with_file_name(format!("{stem}-ghosts.vtu"))
}

/// Writes [`render_normals_vtu`] to `path` and [`render_ghosts_vtu`] to [`ghosts_path`]`(path)`,
/// each atomically, and returns the two paths. A missing folder or a path that is a folder is
/// refused before anything is written.
pub fn write_normals_vtu(path: &Path, p: &BuiltParticles) -> Result<[PathBuf; 2], OutputError> {
    if path.is_dir() {
        return Err(OutputError::Invalid(format!(
            "{}: is a folder; give a file name such as {}",
            path.display(),
            path.join("normals.vtu").display()
        )));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(OutputError::Invalid(format!(
                "{}: the folder {} does not exist",
                path.display(),
                dir.display()
            )));
        }
    }
    let normals = render_normals_vtu(p)?;
    let ghosts_file = ghosts_path(path);
    let ghosts = render_ghosts_vtu(p)?;
    for (file, text) in [(path, &normals), (ghosts_file.as_path(), &ghosts)] {
        write_atomic(file, text.as_bytes()).map_err(|source| OutputError::Io {
            path: file.display().to_string(),
            source,
        })?;
    }
    Ok([path.to_path_buf(), ghosts_file])
}
