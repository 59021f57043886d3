//! The fluid particles of a case: each box's lattice, clipped by the solid cylinders and the
//! floating or rounded wall boxes, with its initial velocity and density.

use super::shapes::{circular_tanks_around, position_tolerance};
use super::sound::Sound;
use super::{
    fill_box, hydrostatic_density, pad, taylor_green, BoxShape, BuiltParticles, Case, CaseError, Checker,
    CylinderShape, FluidBox,
};

/// The fluid of every box into `parts`, less what solid cylinders and floating or rounded wall boxes displace;
/// refuses a box that holds no particle and a
/// Taylor-Green vortex whose pressure no density gives.
pub(super) fn build_fluid(
    ck: &Checker<'_>,
    case: &Case,
    dim: usize,
    cylinders: &[CylinderShape],
    sound: &Sound,
    g_down: f64,
    parts: &mut BuiltParticles,
) -> Result<(), CaseError> {
    let displacing = super::box_shape::displacing_boxes(case, dim);
    for (i, fb) in case.geometry.fluid.iter().enumerate() {
        let start = parts.fluid_pos.len();
        fill_fluid_box(
            ck,
            i,
            fb,
            case.dp,
            dim,
            cylinders,
            &displacing,
            &mut parts.fluid_pos,
        )?;
        let vel = fb.velocity.as_deref().map(pad).unwrap_or([0.0; 3]);
        let top = fb.max[dim - 1];
        for k in start..parts.fluid_pos.len() {
            let p = parts.fluid_pos[k];
            let (rho, vel) = if let Some(u0) = fb.taylor_green {
                vortex_state(ck, i, fb, u0, case.rho0, sound, &p)?
            } else if fb.hydrostatic && g_down > 0.0 {
                (
                    hydrostatic_density(case.rho0, sound.c0, g_down, top - p[dim - 1]),
                    vel,
                )
            } else {
                (case.rho0, vel)
            };
            parts.fluid_rho.push(rho);
            parts.fluid_vel.push(vel);
            parts.fluid_box.push(i);
        }
    }
    Ok(())
}

/// The lattice of fluid box `i` appended to `pos`, less the particles that solid cylinders and
/// floating or rounded wall boxes (`displacing`) displace and those outside a circular tank that
/// bounds the box. Such a box displaces the lattice points closer than `dp/2` to its surface or
/// inside it ([`BoxShape::displaces`]).
#[allow(clippy::too_many_arguments)]
fn fill_fluid_box(
    ck: &Checker<'_>,
    i: usize,
    fb: &FluidBox,
    dp: f64,
    dim: usize,
    cylinders: &[CylinderShape],
    displacing: &[BoxShape],
    pos: &mut Vec<[f64; 3]>,
) -> Result<(), CaseError> {
    let start = pos.len();
    fill_box(&fb.min, &fb.max, dp, dim, pos);
    if pos.len() == start {
        return Err(ck.fail(
            &format!("geometry.fluid[{i}]"),
            format!("the box is thinner than dp = {dp} along some axis and holds no particle"),
        ));
    }
    let solids = cylinders.iter().filter(|c| !c.inside);
    let clip: Vec<&CylinderShape> = solids
        .chain(circular_tanks_around(cylinders, fb, position_tolerance(dp)))
        .collect();
    if clip.is_empty() && displacing.is_empty() {
        return Ok(());
    }
    let tol = position_tolerance(dp);
    let kept: Vec<[f64; 3]> = pos
        .drain(start..)
        .filter(|p| {
            !clip.iter().any(|c| c.drops(p, dp)) && !displacing.iter().any(|b| b.displaces(p, dp, tol))
        })
        .collect();
    if kept.is_empty() {
        return Err(ck.fail(
            &format!("geometry.fluid[{i}]"),
            "every particle of the box lies inside a solid cylinder (within dp/2 of it), a floating or rounded wall box, or outside the circular tank that bounds it".into(),
        ));
    }
    pos.extend(kept);
    Ok(())
}

/// The density and velocity of the Taylor-Green vortex of peak speed `u0` at `p`: the density
/// from the inverse Tait law of the vortex's pressure, refused where that pressure is below `-B`.
fn vortex_state(
    ck: &Checker<'_>,
    i: usize,
    fb: &FluidBox,
    u0: f64,
    rho0: f64,
    sound: &Sound,
    p: &[f64; 3],
) -> Result<(f64, [f64; 3]), CaseError> {
    let (c0, b) = (sound.c0, sound.b);
    let side = fb.max[0] - fb.min[0];
    let (x, y) = (p[0] - fb.min[0], p[1] - fb.min[1]);
    let [u, v] = taylor_green::velocity(u0, side, x, y);
    let press = taylor_green::pressure(rho0, u0, side, x, y);
    if press <= -b {
        return Err(ck.fail(
            &format!("geometry.fluid[{i}].taylor_green"),
            format!(
                "U = {u0} m/s is too fast for c0 = {c0} m/s: the vortex's pressure {press:.1} Pa is below -B = {:.1} Pa, no density gives it",
                -b
            ),
        ));
    }
    let rho = rho0 * (1.0 + press / b).powf(1.0 / crate::eos::GAMMA);
    Ok((rho, [u, v, 0.0]))
}
