//! The pore water against IF97 itself and thermodynamic identities: heating at constant
//! volume follows the isochore, a compression without heat is isentropic, a dilating
//! band cavitates to the saturation pressure.

use iapws97::{Region, State};
use shearband::water::{Grains, PoreWater, WaterError};

const P0: f64 = 1e5;
const T0: f64 = 293.15;

#[test]
fn heating_at_constant_volume_follows_the_isochore() {
    // Grains frozen: the volume stays, the heat all goes to the water.
    let volume = 1e-6;
    let mut water = PoreWater::close(volume, P0, T0).expect("close");
    let v0 = water.state().v();
    let heat_per_kelvin = water.mass_kg() * water.state().cv();
    // 0.01 K first: the initial slope (∂p/∂T)_v, 0.451 MPa/K at 20 °C and 0.1 MPa
    // (DESIGN.md's estimate from IF97, checked here against IF97's own derivative; the
    // slope grows by some 6 % per kelvin, so the secant over 0.01 K is within 3e-4).
    water.advance(0.01 * heat_per_kelvin, volume).expect("step");
    let slope = (water.state().p() - P0) / (water.state().t() - T0);
    let if97 = State::from_pt(P0, T0).expect("state").dpdt_v();
    assert!((slope / if97 - 1.0).abs() < 1e-3, "{slope} vs {if97}");
    assert!((slope - 0.451e6).abs() < 0.005e6, "{slope}");
    // Then on in steps of 0.1 K's worth of heat until p reaches 4 MPa, the load: every
    // state lies on the isochore through v0, as the independent (T, v) pair of the steam
    // tables places it, and the rise takes about 7.2 K (DESIGN.md's IF97 estimate).
    while water.state().p() < 4e6 {
        water.advance(0.1 * heat_per_kelvin, volume).expect("step");
        let s = water.state();
        assert!((s.v() - v0).abs() <= 1e-12 * v0);
        let on_isochore = State::from_tv(s.t(), v0).expect("isochore");
        assert!(
            (s.p() - on_isochore.p()).abs() <= 1e-6 * s.p(),
            "{} vs {}",
            s.p(),
            on_isochore.p()
        );
        assert!(s.t() < T0 + 8.0, "past 8 K at {} Pa", s.p());
    }
    let rise = water.state().t() - T0;
    assert!(7.0 < rise && rise < 7.4, "4 MPa after {rise} K");
    assert_eq!(water.pressure_work_j(), 0.0);
}

#[test]
fn a_compression_without_heat_is_isentropic() {
    let volume = 1e-6;
    let mut water = PoreWater::close(volume, P0, T0).expect("close");
    let s0 = water.state().s();
    // Squeeze by 0.1 % in 100 steps and let it back out: the trapezoidal first law keeps
    // the entropy to second order per step (an explicit p·dV would not).
    for k in 1..=100 {
        water
            .advance(0.0, volume * (1.0 - 1e-5 * f64::from(k)))
            .expect("step");
    }
    assert!(water.state().p() > 2e6, "{}", water.state().p());
    let s_squeezed = water.state().s();
    for k in (0..100).rev() {
        water
            .advance(0.0, volume * (1.0 - 1e-5 * f64::from(k)))
            .expect("step");
    }
    let ds = (s_squeezed - s0).abs().max((water.state().s() - s0).abs());
    assert!(
        ds < 1e-6 * s0.abs().max(1.0),
        "entropy moved by {ds} J/(kg·K)"
    );
    assert!(
        (water.state().p() - P0).abs() < 1e-3 * P0,
        "{}",
        water.state().p()
    );
    // The work done on it came back out.
    assert!(water.pressure_work_j().abs() < 1e-9 * water.mass_kg() * 1e5);
}

#[test]
fn a_dilating_band_cavitates_to_the_saturation_pressure() {
    let volume = 1e-6;
    let mut water = PoreWater::close(volume, P0, T0).expect("close");
    // 1 % more volume: liquid water would need −20 MPa; it cavitates instead.
    for k in 1..=10 {
        water
            .advance(0.0, volume * (1.0 + 1e-3 * f64::from(k)))
            .expect("step");
    }
    assert!(water.is_two_phase());
    assert_eq!(water.state().region(), Region::Four);
    let saturated = State::from_tx(water.state().t(), 0.0).expect("saturation");
    assert!((water.state().p() - saturated.p()).abs() < 1e-9 * saturated.p());
    assert!(
        2e3 < water.state().p() && water.state().p() < 2.5e3,
        "{}",
        water.state().p()
    );
    assert!(water.excess_pressure_pa() < -9.7e4);
}

#[test]
fn the_heat_splits_by_heat_capacity_and_bad_input_is_refused() {
    let water = PoreWater::close(1e-6, P0, T0).expect("close");
    let c_w = water.mass_kg() * water.state().cv();
    // Grains with the water's heat capacity take half.
    let mut grains = Grains {
        mass_kg: c_w / 800.0,
        heat_capacity_j_kgk: 800.0,
        temperature_k: T0,
    };
    let to_water = grains.split_heat(&water, 2.0);
    assert!((to_water - 1.0).abs() < 1e-12);
    assert!((grains.temperature_k - T0 - 1.0 / c_w).abs() < 1e-12);
    assert_eq!(
        PoreWater::close(0.0, P0, T0).unwrap_err(),
        WaterError::NoPoreVolume { volume_m3: 0.0 }
    );
    assert!(matches!(
        PoreWater::close(1e-6, P0, 200.0),
        Err(WaterError::Initial { .. })
    ));
    let mut water = water;
    assert!(matches!(
        water.advance(f64::NAN, 1e-6),
        Err(WaterError::BadHeat { .. })
    ));
    assert!(matches!(
        water.advance(0.0, -1e-6),
        Err(WaterError::BadVolume { .. })
    ));
}
