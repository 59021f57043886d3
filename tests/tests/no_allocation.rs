//! A time step allocates nothing (DBC and mDBC walls, a scheme with and without the gradient
//! pre-pass), nor does sampling the probes after it: a counting global allocator sees no
//! allocation during steps and samples (after the first steps, which size the scratch buffers
//! and rayon's work queues, and the first sample, which sizes the buffer of values).
//!
//! The steps run on a rayon worker thread (`rayon::scope`), as `sph run` does: parallel loops
//! started from outside the pool go through rayon's global injector, which allocates a block of
//! its queue every few dozen jobs (rayon's own bookkeeping, not the solver's).

use sph_solver::build_simulation;
use sph_tests::bundled;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;

static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn steps_allocate_nothing() {
    for (integrator, boundary, ddt) in [
        ("Symplectic", "Dbc", "Fourtakas"),
        ("Verlet", "Dbc", "Fourtakas"),
        ("Symplectic", "Mdbc(velocity: NoSlip)", "Green"),
    ] {
        let s = bundled(
            "dambreak2d_coarse.ron",
            &[
                ("dp: 0.02,", "dp: 0.04,"),
                ("integrator: Symplectic", &format!("integrator: {integrator}")),
                ("boundary: Dbc", &format!("boundary: {boundary}")),
                ("scheme: Fourtakas", &format!("scheme: {ddt}")),
                (
                    "cfl: 0.2),",
                    "cfl: 0.2),\n    probes: (interval: 0.01, \
                     pressure: [(name: \"p\", at: [0.5, 1.0]), (name: \"p_dry\", at: [3.5, 0.1])], \
                     velocity: [(name: \"u\", at: [0.5, 0.5])], \
                     elevation: [(name: \"g\", at: [0.5]), (name: \"g_dry\", at: [3.0])]),",
                ),
            ],
        );
        let probes = s.case().probes.clone().unwrap();
        let mut values = Vec::new();
        let mut sim = build_simulation(&s).unwrap();
        rayon::scope(|_| {
            // warm up: the first steps size the scratch buffers and rayon's queues
            for _ in 0..20 {
                sim.step().unwrap();
            }
            sim.sample_probes(&probes, &mut values);
            ALLOCATIONS.store(0, Ordering::SeqCst);
            COUNTING.store(true, Ordering::SeqCst);
            for _ in 0..200 {
                sim.step().unwrap();
                sim.sample_probes(&probes, &mut values);
            }
            COUNTING.store(false, Ordering::SeqCst);
        });
        let n = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(
            n, 0,
            "{integrator} {boundary} {ddt}: {n} allocations in 200 steps and samples"
        );
        // the probes were sampled: the column in the water is wet, the one at x = 3.5 m dry
        assert_eq!(values.len(), 6);
        assert!(values[0].is_some() && values[1].is_none(), "{values:?}");
    }
    single_precision_steps_with_moving_walls_allocate_nothing();
}

/// The same in single precision, with moving walls (the rolling tank), whose walls and fluid are
/// sorted every step through buffers of positions of their own (`Scratch`). Called from
/// [`steps_allocate_nothing`], not a test of its own: the allocation counter is global, and a
/// second test running beside the first would count the other's allocations.
fn single_precision_steps_with_moving_walls_allocate_nothing() {
    let s = bundled(
        "sloshing2d.ron",
        &[
            ("dp: 0.01,", "dp: 0.02,"),
            ("kernel: WendlandC2,", "kernel: WendlandC2, precision: Single,"),
        ],
    );
    assert_eq!(s.case().precision, sph_solver::case::Precision::Single);
    let mut sim = build_simulation(&s).unwrap();
    rayon::scope(|_| {
        for _ in 0..20 {
            sim.step().unwrap();
        }
        ALLOCATIONS.store(0, Ordering::SeqCst);
        COUNTING.store(true, Ordering::SeqCst);
        for _ in 0..200 {
            sim.step().unwrap();
        }
        COUNTING.store(false, Ordering::SeqCst);
    });
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(
        n, 0,
        "single precision, moving walls: {n} allocations in 200 steps"
    );
}
