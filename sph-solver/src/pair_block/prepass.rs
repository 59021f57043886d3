//! The diffusion pre-pass's pairs in a block: the kernel gradient factor `F_ab` and the volume
//! `V_b = m / rho_b` of each pair computed in SIMD lanes, then the pairs handed to the scheme's
//! [`DensityDiffusion::prepass_pair`] one by one in the order they were gathered, so the sums
//! are bitwise those of a pair-by-pair pre-pass (the reasoning of the parent module).

use super::{pad, Isa, PairBlock, BLOCK};
use crate::pair::{PairGeometry, PairTerms};
use crate::viscosity::Inviscid;
use sph_ddt::DensityDiffusion;
use sph_kernels::{Components, Kernel, KernelFn, Real, Vector};

/// The particle `a` whose pre-pass sums are taken: the density the scheme diffuses for it
/// (`DensityDiffusion::diffused_density`) and its sound speed `c(rho_a)`.
#[derive(Clone, Copy)]
pub(crate) struct PrepassCentre<R> {
    pub rho_ddt: R,
    pub c: R,
}

/// The pre-pass sums of one particle and the number of neighbours they hold.
pub(crate) type PrepassSums<A> = (A, usize);

impl<V: Vector, G: Components<V::Real> + Default> PairBlock<V, G> {
    /// Adds the block's pairs to `a`'s pre-pass sums and empties the block. `rho(b)` gives
    /// neighbour `b`'s density and the density the scheme diffuses for it; `seen(k, b)` is
    /// called for the `k`-th neighbour `b` (counting from the sums' count), in order.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn flush_prepass<K, D>(
        &mut self,
        sums: PrepassSums<D::Accumulator>,
        pt: &PairTerms<V, KernelFn<K, V>, D, Inviscid>,
        a: &PrepassCentre<V::Real>,
        mass: V::Real,
        rho: impl Fn(usize) -> (V::Real, V::Real),
        mut seen: impl FnMut(usize, usize),
        isa: Isa,
    ) -> PrepassSums<D::Accumulator>
    where
        K: Kernel,
        D: DensityDiffusion<V>,
    {
        let len = self.len;
        let (mut acc, count) = sums;
        for i in 0..len {
            let (rho_b, rho_ddt_b) = rho(self.idx[i] as usize);
            self.rho[i] = rho_b;
            self.rho_ddt[i] = rho_ddt_b;
        }
        match isa {
            Isa::Baseline => self.prepass_baseline(&pt.kernel, mass),
            // SAFETY: `Isa::Avx2` is only chosen on a processor that has AVX2 and FMA
            // (`Isa::widest`).
            #[cfg(target_arch = "x86_64")]
            Isa::Avx2 => unsafe { self.prepass_avx2(&pt.kernel, mass) },
        }
        self.len = 0;
        for i in 0..len {
            seen(count + i, self.idx[i] as usize);
            let r_ab = V::from_fn(|d| self.r[d][i]);
            let r2 = self.r2[i];
            let geometry = PairGeometry {
                r_ab,
                r2,
                f_ab: self.t_cont[i],
                inv_r2_eta2: V::Real::ONE / (r2 + pt.eta2),
            };
            let pair = pt.ddt_pair(&geometry, a.rho_ddt, a.c, self.rho_ddt[i], self.rho[i]);
            pt.ddt.prepass_pair(&mut acc, &pair, self.t_diff[i]);
        }
        (acc, count + len)
    }

    /// [`PairBlock::prepass_lanes`] for the baseline, out of line as the AVX2 build is.
    #[inline(never)]
    fn prepass_baseline<K: Kernel>(&mut self, kernel: &KernelFn<K, V>, mass: V::Real) {
        self.prepass_lanes(kernel, mass)
    }

    /// [`PairBlock::prepass_lanes`] compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn prepass_avx2<K: Kernel>(&mut self, kernel: &KernelFn<K, V>, mass: V::Real) {
        self.prepass_lanes(kernel, mass)
    }

    /// `F_ab` (in the continuity term's array) and `V_b = m / rho_b` (in the diffusion term's)
    /// for every pair of the block, over a whole number of vector iterations (as
    /// [`PairBlock::compute`]).
    #[inline(always)]
    fn prepass_lanes<K: Kernel>(&mut self, kernel: &KernelFn<K, V>, mass: V::Real) {
        let len = self.len.next_multiple_of(pad::<V::Real>()).min(BLOCK);
        for i in 0..len {
            self.t_cont[i] = kernel.grad_factor(self.r2[i].sqrt());
            self.t_diff[i] = mass / self.rho[i];
        }
    }
}
