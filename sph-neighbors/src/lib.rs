//! # sph-neighbors
//!
//! A cell-linked neighbour grid for SPH. Cells have the side of the kernel support (`2h`), so the
//! neighbours of a particle lie in its own cell and the adjacent ones (3x3 in 2D, 3x3x3 in 3D).
//! Particles are sorted by cell with a counting sort into contiguous per-cell ranges, and the
//! caller reorders its structure-of-arrays fields by the returned permutation ([`permute`]), so
//! the inner loop walks memory in order. The grid follows the particle bounds every rebuild, and
//! excluded particles (left the domain, for example) are moved to the end and never yielded.
//!
//! Axes can be made periodic ([`CellGrid::set_periodic`]): the grid then spans the period on
//! that axis, the neighbour cells wrap around it, and the displacements yielded are minimum
//! images. The period must hold at least three cells, so that each neighbour is found once.
//!
//! The query [`CellGrid::for_each_neighbor`] takes a generic closure, which inlines into the
//! caller's loop: no boxed closure, no allocation. [`CellGrid::fold_neighbors`] is the same
//! query with a state passed by value, for loops that sum over the neighbours: the sums then stay
//! in registers (captured by reference, they would be kept in memory, their addresses escaping
//! into the never-inlined periodic query).
//!
//! ## Example
//! Sort a 10 x 10 lattice into the grid, reorder it, and count each particle's neighbours within
//! the cell size: the grid finds what a brute-force search finds.
//! ```
//! use sph_neighbors::glam::DVec2;
//! use sph_neighbors::{permute, CellGrid};
//!
//! let mut pos: Vec<DVec2> = (0..100).map(|i| DVec2::new((i % 10) as f64, (i / 10) as f64)).collect();
//! let radius = 1.5;
//! let mut grid = CellGrid::<DVec2>::new(radius);
//! let order = grid.sort(&pos, None).unwrap().to_vec();
//! let mut scratch = Vec::new();
//! permute(&order, &mut pos, &mut scratch);
//!
//! let mut count = 0;
//! grid.for_each_neighbor(DVec2::new(5.0, 5.0), &pos, |_j, _r, _r2| count += 1);
//! assert_eq!(count, 9); // itself, 4 at distance 1 and 4 at sqrt(2) < 1.5
//! let sum_r2 = grid.fold_neighbors(DVec2::new(5.0, 5.0), &pos, 0.0, |s, _j, _r, r2| s + r2);
//! assert_eq!(sum_r2, 4.0 * 1.0 + 4.0 * 2.0);
//!
//! for &x in &pos {
//!     let found = grid.fold_neighbors(x, &pos, 0, |n, _j, _r, _r2| n + 1);
//!     let brute = pos.iter().filter(|&&y| (x - y).length_squared() < radius * radius).count();
//!     assert_eq!(found, brute);
//! }
//! ```
#![warn(missing_docs)]

mod grid;
mod periodic;
mod permute;

pub use grid::{CellGrid, GridError, DEFAULT_MAX_CELLS};
pub use permute::permute;
pub use sph_kernels::{self, glam};
