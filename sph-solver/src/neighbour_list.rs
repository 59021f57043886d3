//! The fluid-fluid neighbours of one force evaluation, recorded by the diffusion pre-pass and
//! read back by the force loop, so the schemes with a pre-pass (Antuono, Green) search the cell
//! grid once per evaluation instead of twice.
//!
//! Each particle has a fixed-size slot of `stride` entries: the neighbours' indices, 4 bytes
//! each, in the query's order. The force loop computes each offset again with the query's own
//! formula (`CellGrid::displacement`: `x_a - x_b`, the minimum image on a periodic axis), so it
//! sees exactly the pairs, offsets and order of a second query, and its sums are bitwise the
//! same. The particle itself is left out. The slots are written in
//! parallel, each by its own particle's task (a gather), so the list does not depend on the
//! number of threads.
//!
//! The stride starts from the number of lattice sites in the kernel support with a margin; a
//! particle with more neighbours than that (a compressed region) makes the pre-pass report its
//! count, the stride grows to it with the same margin and the pre-pass runs again. Growing
//! allocates, once per new maximum; the buffers are otherwise reused, so a step allocates
//! nothing.
//!
//! The list is kept in 2D only ([`keeps_list`]): there it is 42 entries, 168 B a particle at
//! `h = sqrt(2) dp`; in 3D it would be 266 entries, 1.06 KB a particle at `h = sqrt(3) dp`, five
//! times the rest of the state, so in 3D the force loop searches the grid again, with the same
//! pairs in the same order.

/// The neighbour slots of the active fluid (see the module).
#[derive(Debug, Default)]
pub(crate) struct NeighbourList {
    /// Entries per particle.
    stride: usize,
    /// Neighbours recorded per particle (at most `stride`).
    count: Vec<u32>,
    /// `entries[a * stride + k]`: the `k`-th neighbour `b` of `a`.
    entries: Vec<u32>,
}

/// The slots of one particle, written by its pre-pass task.
pub(crate) struct Slot<'a> {
    count: &'a mut u32,
    entries: &'a mut [u32],
}

impl Slot<'_> {
    /// Records the `k`-th neighbour (`k` counts every neighbour seen, so that an overflow is
    /// known: entries past the stride are dropped and reported by [`Slot::finish`]).
    #[inline(always)]
    pub fn record(&mut self, k: usize, b: usize) {
        if let Some(e) = self.entries.get_mut(k) {
            *e = b as u32;
        }
    }

    /// Closes the slot after `seen` neighbours; returns `seen` (more than the stride: the list
    /// must grow and the pass run again).
    #[inline(always)]
    pub fn finish(self, seen: usize) -> usize {
        *self.count = seen.min(self.entries.len()) as u32;
        seen
    }
}

impl NeighbourList {
    /// Sizes the list for `n` particles: the stride is `first_stride` the first time, then
    /// the one already reached. Allocates only when that needs more room than the buffers have.
    pub fn prepare(&mut self, n: usize, first_stride: usize) {
        if self.stride == 0 {
            self.stride = first_stride.max(1);
        }
        let len = n * self.stride;
        self.count.resize(n, 0);
        self.entries.resize(len, 0);
    }

    /// Grows the stride for a particle that had `seen` neighbours, with a quarter more and four
    /// entries of margin, for `n` particles.
    pub fn grow(&mut self, n: usize, seen: usize) {
        self.stride = seen + seen / 4 + 4;
        self.prepare(n, self.stride);
    }

    /// An empty list that starts from `stride` (tests: a stride too small for the neighbours,
    /// to exercise the growth).
    #[cfg(test)]
    pub fn with_stride(stride: usize) -> Self {
        Self {
            stride,
            ..Default::default()
        }
    }

    /// The entries per particle.
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// One slot per particle, for the first `n`, in order (for a parallel zip).
    pub fn slots(&mut self, n: usize) -> impl rayon::iter::IndexedParallelIterator<Item = Slot<'_>> {
        use rayon::prelude::*;
        let s = self.stride;
        self.count[..n]
            .par_iter_mut()
            .zip(self.entries[..n * s].par_chunks_mut(s))
            .map(|(count, entries)| Slot { count, entries })
    }

    /// The recorded neighbours `b` of particle `a`.
    #[inline(always)]
    pub fn neighbours(&self, a: usize) -> &[u32] {
        let start = a * self.stride;
        &self.entries[start..start + self.count[a] as usize]
    }
}

/// Whether the schemes with a pre-pass keep its neighbour list in `dim` dimensions (see the
/// module): in 2D only.
pub(crate) const fn keeps_list(dim: usize) -> bool {
    dim == 2
}

/// The stride to start from: the lattice sites (spacing `dp`) within the support radius
/// `2h` in `dim` dimensions, `pi (2h/dp)^2` or `4/3 pi (2h/dp)^3`, with half again as margin
/// (the free surface has fewer, a compressed region more).
pub(crate) fn initial_stride(dim: usize, support_over_dp: f64) -> usize {
    let sites = match dim {
        1 => 2.0 * support_over_dp,
        2 => std::f64::consts::PI * support_over_dp.powi(2),
        _ => 4.0 / 3.0 * std::f64::consts::PI * support_over_dp.powi(3),
    };
    (1.5 * sites).ceil() as usize + 4
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;
    use rayon::prelude::*;

    #[test]
    fn slots_record_in_order_and_report_an_overflow() {
        let mut list = NeighbourList::default();
        list.prepare(3, 2);
        assert_eq!(list.stride(), 2);
        // particle a sees a + 1 neighbours: the third overflows a stride of 2
        let seen: Vec<usize> = list
            .slots(3)
            .enumerate()
            .map(|(a, mut slot)| {
                for k in 0..=a {
                    slot.record(k, 10 * a + k);
                }
                slot.finish(a + 1)
            })
            .collect();
        assert_eq!(seen, vec![1, 2, 3]);
        assert_eq!(list.neighbours(0), &[0]);
        assert_eq!(list.neighbours(1), &[10, 11]);
        assert_eq!(list.neighbours(2), &[20, 21], "kept the first `stride`");
        list.grow(3, 3);
        assert_eq!(list.stride(), 7, "3 seen, a quarter (0) and 4 more");
        // a later request keeps the grown stride
        list.prepare(3, 2);
        assert_eq!(list.stride(), 7);
    }

    #[test]
    fn a_list_too_small_grows_and_the_evaluation_is_unchanged() {
        // a 2D dam break with DBC walls, one force evaluation with Antuono's pre-pass: with the
        // stride sized from the kernel, and with a stride of 3 that every interior particle
        // overflows (about 20 neighbours), which makes the pre-pass grow the list and run again.
        // The accelerations and density rates must be bitwise the same.
        use crate::case::parse_case;
        use crate::dispatch::{fluid_of, params_of, walls_of};
        use crate::viscosity::Artificial;
        use crate::Solver;
        use sph_boundary::Dbc;
        use sph_ddt::{Antuono, NearWall};
        use sph_kernels::BuiltinKernel;
        let s = parse_case(
            r#"(
            dimension: 2, dp: 0.05,
            sound_speed: CoefSound(coef: 20.0, depth: 1.0),
            time: (end: 0.01, output_interval: 0.01),
            geometry: (
                fluid: [(min: [0.0, 0.0], max: [0.5, 1.0], hydrostatic: true)],
                tanks: [(min: [0.0, 0.0], max: [1.5, 1.2], layers: 3)],
            ),
        )"#,
            "list.ron",
            "list",
        )
        .unwrap();
        let solver = || {
            let p = params_of::<DVec2>(&s);
            let ddt = Antuono::new(0.1, p.h, p.c0, NearWall::SwitchOff);
            let visc = Artificial { alpha: 0.02, h: p.h };
            Solver::<DVec2, _, _, _>::new(
                p,
                BuiltinKernel::WendlandC2,
                ddt,
                Dbc { rho0: 1000.0 },
                visc,
                DVec2::new(0.0, -9.81),
                fluid_of(&s),
                walls_of(&s),
            )
            .unwrap()
        };
        let mut sized = solver();
        let mut small = solver();
        small.terms.neighbours = NeighbourList::with_stride(3);
        sized.terms.evaluate(&mut sized.core);
        small.terms.evaluate(&mut small.core);
        let n = sized.core.fluid.n_active;
        assert!(n > 100);
        let most = (0..n)
            .map(|a| sized.terms.neighbours.neighbours(a).len())
            .max()
            .unwrap();
        assert!(
            most > 3 && small.terms.neighbours.stride() >= most,
            "{most} {}",
            small.terms.neighbours.stride()
        );
        assert_eq!(sized.core.fluid.acc[..n], small.core.fluid.acc[..n]);
        assert_eq!(sized.core.fluid.drho[..n], small.core.fluid.drho[..n]);
        for a in 0..n {
            assert_eq!(
                sized.terms.neighbours.neighbours(a),
                small.terms.neighbours.neighbours(a)
            );
        }
    }

    #[test]
    fn initial_stride_covers_the_lattice_support() {
        // the lattice sites strictly within the support radius, counted, against the stride
        // (2D h = sqrt(2) dp: 21 sites, the particle and 20 neighbours; 3D h = sqrt(3) dp: the
        // 2h sphere of radius 3.46 dp)
        let count = |dim: u32, radius: f64| {
            let k = radius.ceil() as i64;
            let mut n = 0;
            for i in -k..=k {
                for j in -k..=k {
                    for l in if dim == 3 { -k..=k } else { 0..=0 } {
                        if (((i * i + j * j + l * l) as f64).sqrt()) < radius {
                            n += 1;
                        }
                    }
                }
            }
            n
        };
        let (r2, r3) = (2.0 * 2f64.sqrt(), 2.0 * 3f64.sqrt());
        assert_eq!(count(2, r2), 21);
        assert!(initial_stride(2, r2) > count(2, r2), "{}", initial_stride(2, r2));
        assert!(
            initial_stride(3, r3) > count(3, r3),
            "{} {}",
            initial_stride(3, r3),
            count(3, r3)
        );
    }
}
