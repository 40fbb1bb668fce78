//! The packing: faces and grains from one tessellation, the pores exactly what the
//! shrinking leaves.

use dem_core::{Params, State};
use shearband::packing::build;
use voronoi::{Lattice, Strip, TessellationConfig};

fn config(layers: usize, columns: usize, seed: u64) -> TessellationConfig {
    TessellationConfig {
        strip: Strip {
            rows: layers + 2,
            columns,
            cell_size_m: 1e-3,
            lattice: Lattice::Square,
        },
        jitter: 0.5,
        seed,
        lloyd_iterations: 0,
    }
}

#[test]
fn the_faces_are_the_outer_rows_and_the_pores_are_what_shrinking_leaves() {
    let shrink = 0.9;
    let packing = build(&config(10, 30, 1), shrink).expect("packing");
    let setup = &packing.setup;
    assert_eq!(
        setup.grains.len() + setup.lower_face.len() + setup.upper_face.len(),
        360
    );
    assert_eq!((setup.lower_face.len(), setup.upper_face.len()), (30, 30));
    // The band between the jagged faces is the middle cells' union; the grains are those
    // cells shrunk, so the pores are (1 − s²) of it (no grain touches another yet).
    let cells: f64 = setup
        .grains
        .iter()
        .map(|g| g.area() / (shrink * shrink))
        .sum();
    let state = State::new(&Params::default(), setup.clone()).expect("state");
    let expected = (1.0 - shrink * shrink) * cells;
    assert!(
        (state.pore_area_m2() - expected).abs() < 1e-12 * expected,
        "{} vs {expected}",
        state.pore_area_m2()
    );
    // …and the middle cells fill the strip less the faces: the faces tile from the walls.
    let faces: f64 = setup
        .lower_face
        .iter()
        .chain(&setup.upper_face)
        .map(|p| p.area())
        .sum();
    let strip = 0.03 * 0.012;
    assert!((cells + faces - strip).abs() < 1e-12 * strip);
    assert_eq!(state.contacts().count(), 0);
}

#[test]
fn the_same_seed_gives_the_same_packing_and_another_seed_another() {
    let a = build(&config(6, 30, 3), 0.9).expect("packing");
    let b = build(&config(6, 30, 3), 0.9).expect("packing");
    let c = build(&config(6, 30, 4), 0.9).expect("packing");
    assert_eq!(a.setup, b.setup);
    assert_ne!(a.setup.grains, c.setup.grains);
}
