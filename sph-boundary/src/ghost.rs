//! What a ghost node sees of the fluid: the first-order corrected interpolation of mDBC
//! (English et al. 2022), its fallbacks' ingredients and its conditioning.

use crate::model::FluidSampler;
use crate::small_system::{solve, solve_and_invert};
use sph_kernels::{Kernel, KernelFn, Real, Vector};

/// The fluid around one ghost node `x_g`, gathered once; both mDBC variants decide from it.
///
/// With `x_bg = x_b - x_g`, `W = W(x_g - x_b)`, `grad W = grad_g W` (`d` = 2 or 3):
/// `A [rho_g, grad rho_g]^T = [sum_b m_b W, sum_b m_b grad W]^T`,
/// `A = sum_b V_b [[W, x_bg^T W], [grad W, grad W x_bg^T]]` (`(d+1) x (d+1)`).
#[derive(Clone, Copy, Debug)]
pub struct GhostSample<V: Vector> {
    /// `rho_g` and `grad rho_g` from the corrected system; `None` when `A` is singular.
    pub corrected: Option<(V::Real, V)>,
    /// `det A` (0 when singular).
    pub det: V::Real,
    /// The scaled condition number `dp^2 ||A||_inf ||A^-1||_inf` (infinite when singular or not
    /// asked for).
    pub condition: V::Real,
    /// The Shepard density `sum_b m_b W / sum_b V_b W`.
    pub shepard_rho: V::Real,
    /// The Shepard velocity `v_g = sum_b v_b V_b W / sum_b V_b W`.
    pub velocity: V,
    /// The kernel sum `sum_b V_b W`.
    pub kernel_sum: V::Real,
}

/// The sums of one ghost node's gather: the moment matrix of the first-order correction, its
/// right-hand side, the Shepard sum and the kernel-weighted velocity.
#[derive(Clone, Copy)]
struct GhostSums<V: Vector> {
    a: [[V::Real; 4]; 4],
    rhs: [V::Real; 4],
    shepard: V::Real,
    vel: V,
    any: bool,
}

/// Gathers the fluid within the kernel support of the ghost node `x_g`; `None` when no fluid
/// particle is there. The condition number is computed only when `dp` (its scale) is given
/// (infinite otherwise: the original variant does not use it and skips the inverse).
#[inline(always)]
pub fn sample_ghost<V: Vector, K: Kernel, S: FluidSampler<V>>(
    kernel: &KernelFn<K, V>,
    x_g: V::Position,
    dp: Option<V::Real>,
    fluid: &S,
) -> Option<GhostSample<V>> {
    let dim = V::DIM;
    let zero = V::Real::ZERO;
    let init = GhostSums {
        a: [[zero; 4]; 4],
        rhs: [zero; 4],
        shepard: zero,
        vel: V::ZERO,
        any: false,
    };
    let sums = fluid.fold_fluid_near(x_g, init, |mut s, r_gb, r2, m_b, rho_b, v_b| {
        let GhostSums {
            a,
            rhs,
            shepard,
            vel,
            any,
        } = &mut s;
        let r = r2.sqrt();
        let w = kernel.value(r);
        let grad = r_gb * kernel.grad_factor(r);
        let v_b_vol = m_b / rho_b;
        let x_bg = -r_gb;
        *any = true;
        *shepard += v_b_vol * w;
        *vel += v_b * (v_b_vol * w);
        // row 0: [W, x_bg W]; row 1 + i: [d_i W, x_bg d_i W]
        a[0][0] += v_b_vol * w;
        rhs[0] += m_b * w;
        for j in 0..dim {
            a[0][1 + j] += v_b_vol * x_bg.get(j) * w;
        }
        for i in 0..dim {
            let gi = grad.get(i);
            a[1 + i][0] += v_b_vol * gi;
            rhs[1 + i] += m_b * gi;
            for j in 0..dim {
                a[1 + i][1 + j] += v_b_vol * x_bg.get(j) * gi;
            }
        }
        s
    });
    let GhostSums {
        a,
        rhs,
        shepard,
        vel,
        any,
    } = sums;
    if !any || shepard <= zero {
        return None;
    }
    let n = dim + 1;
    let infinite = V::Real::from_f64(f64::INFINITY);
    let (det, x, condition) = match dp {
        // one elimination for the solution and the inverse (the condition number's)
        Some(dp) => {
            let (det, x, inv) = solve_and_invert(a, rhs, n);
            let condition = inv.map_or(infinite, |inv| dp * dp * inf_norm(&a, n) * inf_norm(&inv, n));
            (det, x, condition)
        }
        None => {
            let (det, x) = solve(a, rhs, n);
            (det, x, infinite)
        }
    };
    let corrected = x.map(|x| (x[0], V::from_fn(|i| x[1 + i])));
    Some(GhostSample {
        corrected,
        det,
        condition,
        shepard_rho: rhs[0] / shepard,
        velocity: vel * (V::Real::ONE / shepard),
        kernel_sum: shepard,
    })
}

/// The infinity norm (largest absolute row sum) of the leading `n x n` block.
fn inf_norm<R: Real>(a: &[[R; 4]; 4], n: usize) -> R {
    let mut best = R::ZERO;
    for row in a.iter().take(n) {
        let s = row[..n].iter().fold(R::ZERO, |s, &x| s + x.abs());
        best = best.max(s);
    }
    best
}
