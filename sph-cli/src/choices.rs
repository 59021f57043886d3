//! The values of the flags that pick density diffusion schemes, validation scenes, trade-study
//! scenes, wall conditions and kernels. The types of the last four wrap the studies' own types
//! and give clap their values, with the names and help its derive would give them.

use clap::builder::PossibleValue;
use clap::ValueEnum;
use sph_solver::case::{DdtScheme, Precision};
use sph_studies::tradeoff::config::{Kernel, TradeScene, Wall};
use sph_studies::validate::SceneName;

/// A clap value type wrapping `$inner`: its values, each with its name and help.
macro_rules! choice {
    ($(#[$doc:meta])* $wrapper:ident($inner:ident) { $($variant:ident => $name:literal: $help:literal,)* }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug)]
        pub struct $wrapper(pub $inner);

        impl ValueEnum for $wrapper {
            fn value_variants<'a>() -> &'a [Self] {
                &[$($wrapper($inner::$variant)),*]
            }

            fn to_possible_value(&self) -> Option<PossibleValue> {
                Some(match self.0 {
                    $($inner::$variant => PossibleValue::new($name).help($help),)*
                })
            }
        }
    };
}

choice! {
    /// A value of `sph validate --scenes`.
    ValidateScene(SceneName) {
        Hydrostatic => "hydrostatic": "Still water, DBC and mDBC",
        Dambreak => "dambreak": "The coarse 2D dam break",
        StandingWave => "standing-wave": "The standing wave in a 1 m tank",
        Sloshing => "sloshing": "The rolling tank of SPHERIC benchmark 10",
        TaylorGreen => "taylor-green": "The Taylor-Green vortex",
        WaveFlume => "wave-flume": "The wave flume (20 s: about 19 min on 2 cores)",
    }
}

choice! {
    /// A value of `sph tradeoff --scenes`.
    TradeoffScene(TradeScene) {
        Hydrostatic => "hydrostatic": "Still water in the 1 m tank of `sph validate`, held for `t sqrt(g/H) = 20`",
        Dambreak => "dambreak": "The 2D dam break of `cases/dambreak2d_coarse.ron`, to t = 0.75 s (past the impact)",
        WaveFlume => "wave-flume": "The wave flume of `cases/wave_flume2d.ron` (damped), to t = 10 s",
    }
}

choice! {
    /// A value of `sph tradeoff --walls`.
    WallChoice(Wall) {
        Dbc => "dbc": "Dynamic boundary conditions",
        Mdbc => "mdbc": "Modified DBC with the wall's own velocity",
    }
}

choice! {
    /// A value of `sph tradeoff --kernels`.
    KernelChoice(Kernel) {
        C2 => "c2": "Wendland C2",
        C4 => "c4": "Wendland C4",
    }
}

choice! {
    /// A value of `--precision`.
    PrecisionChoice(Precision) {
        Double => "double": "Every value in f64",
        Single => "single": "Velocities, densities and the pair terms in f32; positions in f64",
    }
}

/// The values picked, unwrapped; none picked: `all`.
pub fn picked_or_all<W: Copy, T: Copy>(picked: &[W], unwrap: fn(W) -> T, all: &[T]) -> Vec<T> {
    if picked.is_empty() {
        all.to_vec()
    } else {
        picked.iter().map(|&w| unwrap(w)).collect()
    }
}

/// Scheme names (case-insensitive) into schemes; none given: every scheme.
pub fn parse_schemes(names: &[String]) -> Result<Vec<DdtScheme>, String> {
    let mut schemes = Vec::new();
    for name in names {
        match DdtScheme::ALL
            .into_iter()
            .find(|s| format!("{s:?}").eq_ignore_ascii_case(name.trim()))
        {
            Some(s) => schemes.push(s),
            None => return Err(format!("--schemes: unknown scheme {name:?}")),
        }
    }
    if schemes.is_empty() {
        schemes = DdtScheme::ALL.to_vec();
    }
    Ok(schemes)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each flag lists every value of its type, in the studies' order.
    #[test]
    fn every_value_in_order() {
        fn inner<W: ValueEnum + Copy, T>(unwrap: fn(W) -> T) -> Vec<T> {
            W::value_variants().iter().map(|&w| unwrap(w)).collect()
        }
        assert_eq!(inner(|w: ValidateScene| w.0), SceneName::ALL);
        assert_eq!(inner(|w: TradeoffScene| w.0), TradeScene::ALL);
        assert_eq!(inner(|w: WallChoice| w.0), Wall::ALL);
        assert_eq!(inner(|w: KernelChoice| w.0), Kernel::ALL);
        assert_eq!(
            inner(|w: PrecisionChoice| w.0),
            [Precision::Double, Precision::Single]
        );
    }
}
