//! DBC, mDBC or no walls, chosen at run time: one solver type for all three.

use crate::dbc::Dbc;
use crate::mdbc::Mdbc;
use crate::model::{FluidSampler, WallModel, WallView};
use sph_kernels::{Kernel, KernelFn, Real, Vector};

/// DBC or mDBC behind one type. The two differ only in what happens before a force evaluation
/// (mDBC's ghost-node extrapolation) and in the wall continuity update (DBC's): both once per
/// evaluation, outside the fluid's pair loop, which is the same code for both. So a solver needs
/// no separate monomorphisation per wall model; the branch is taken once per evaluation, not per
/// pair (a solver generic over [`Dbc`] or [`Mdbc`] directly works too).
///
/// [`Walls::None`] is a scene without wall particles: its wall loops run over no particles (a
/// query of an empty grid per fluid particle), where [`crate::NoWalls`] compiles them out; the
/// solver takes it so that a scene without walls needs no force loop of its own (the build
/// compiles half as many).
#[derive(Clone, Copy, Debug)]
pub enum Walls<R> {
    /// No wall particles.
    None,
    /// Dynamic boundary conditions.
    Dbc(Dbc<R>),
    /// Modified dynamic boundary conditions.
    Mdbc(Mdbc<R>),
}

impl<V: Vector> WallModel<V> for Walls<V::Real> {
    const NAME: &'static str = "DBC/mDBC";
    const WALL_CONTINUITY: bool = true;

    fn name(&self) -> &'static str {
        match self {
            Walls::None => "none",
            Walls::Dbc(_) => "DBC",
            Walls::Mdbc(m) if m.clone.is_some() => "mDBC (pressure clone)",
            Walls::Mdbc(_) => "mDBC",
        }
    }

    #[inline(always)]
    fn integrates_continuity(&self) -> bool {
        matches!(self, Walls::Dbc(_))
    }

    fn prepare<K: Kernel, S: FluidSampler<V>>(
        &self,
        kernel: &KernelFn<K, V>,
        walls: WallView<'_, V>,
        fluid: &S,
    ) {
        match self {
            Walls::None => {}
            Walls::Dbc(d) => WallModel::<V>::prepare(d, kernel, walls, fluid),
            Walls::Mdbc(m) => WallModel::<V>::prepare(m, kernel, walls, fluid),
        }
    }

    #[inline(always)]
    fn no_penetration(&self) -> bool {
        match self {
            Walls::None | Walls::Dbc(_) => false,
            Walls::Mdbc(m) => m.no_penetration,
        }
    }

    #[inline(always)]
    fn admissible_density(&self, rho: V::Real) -> V::Real {
        match self {
            Walls::None => rho,
            Walls::Dbc(d) => rho.max(d.rho0),
            Walls::Mdbc(m) => rho.max(m.rho0),
        }
    }
}
