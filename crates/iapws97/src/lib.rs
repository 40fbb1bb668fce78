//! IAPWS-IF97: the thermodynamic properties of water and steam (IAPWS R7-97(2012)).
//!
//! All five regions with IF97's region selection, the saturation line, the supplementary
//! backward equations (SR2-01, SR3-03, SR4-04, SR5-05, in [`backward`]), and states from
//! the pairs (p,T), (p,x), (T,x), (T,v), (u,v), (p,h), (p,s), (p,u), (p,v), (h,s), (T,h),
//! (T,s) and (T,u), each by its own constructor or by [`State::from_pair`]. The (u,v)
//! flash, the state of a closed volume of water given its energy, converges everywhere in
//! IF97's range, two-phase included. Every pair takes a warm start from a nearby state
//! ([`State::from_pair_warm`], [`State::from_uv_warm`]): the same state in two or three
//! evaluations of one equation. The viscosity (IAPWS R12-08), thermal conductivity (IAPWS R15-11) and surface
//! tension (IAPWS R1-76) are in [`transport`].
//!
//! Every input and output is in SI base units: Pa, K, m³/kg, J/kg, J/(kg·K), m/s. The
//! crate depends on nothing beyond `std` (an optional `serde` feature derives
//! `Serialize`/`Deserialize` for the public types), never panics and never returns a NaN
//! for finite input: what cannot be computed is an [`Error`] that says why. Every value a
//! [`State`] carries comes from the basic equations; the backward equations only start the
//! solves.
//!
//! # Examples
//!
//! ```
//! # fn main() -> Result<(), iapws97::Error> {
//! use iapws97::{Region, State};
//!
//! // R7-97 Table 5, region 1 at 3 MPa and 300 K: v = 0.100215168e-2 m³/kg,
//! // h = 0.115331273e3 kJ/kg, w = 0.150773921e4 m/s.
//! let liquid = State::from_pt(3e6, 300.0)?;
//! assert_eq!(liquid.region(), Region::One);
//! assert!((liquid.v() / 0.100215168e-2 - 1.0).abs() < 5e-9);
//! assert!((liquid.h() / 0.115331273e6 - 1.0).abs() < 5e-9);
//! assert!((liquid.w().unwrap() / 0.150773921e4 - 1.0).abs() < 5e-9);
//!
//! // Table 15, region 2 at 30 MPa and 700 K: v = 0.542946619e-2 m³/kg.
//! let steam = State::from_pt(30e6, 700.0)?;
//! assert_eq!(steam.region(), Region::Two);
//! assert!((steam.v() / 0.542946619e-2 - 1.0).abs() < 5e-9);
//!
//! // Table 42, region 5 at 0.5 MPa and 1500 K: v = 0.138455090e1 m³/kg,
//! // s = 0.965408875e1 kJ/(kg·K).
//! let hot = State::from_pt(0.5e6, 1500.0)?;
//! assert_eq!(hot.region(), Region::Five);
//! assert!((hot.v() / 0.138455090e1 - 1.0).abs() < 5e-9);
//! assert!((hot.s() / 0.965408875e4 - 1.0).abs() < 5e-9);
//!
//! // Table 33, region 3: 650 K and 25.5837018 MPa is the state of ρ = 500 kg/m³, whose
//! // h is 0.186343019e4 kJ/kg. (p,T) solves Eq. 28 for the density: ρ comes back to what
//! // the printed p's last digit fixes.
//! let dense = State::from_pt(25.583_701_8e6, 650.0)?;
//! assert_eq!(dense.region(), Region::Three);
//! assert!((dense.rho() - 500.0).abs() < 1e-3);
//! assert!((dense.h() / 0.186343019e7 - 1.0).abs() < 1e-8);
//! # Ok(())
//! # }
//! ```
//!
//! The saturation line and the inverse pairs:
//!
//! ```
//! # fn main() -> Result<(), iapws97::Error> {
//! use iapws97::{Error, Region, State};
//!
//! // R7-97 Table 35: p_s(500 K) = 0.263889776e1 MPa; Table 36: T_s(1 MPa) = 0.453035632e3 K.
//! let boiling = State::from_tx(500.0, 0.0)?;
//! assert!((boiling.p() / 0.263889776e7 - 1.0).abs() < 5e-9);
//! let wet = State::from_px(1e6, 0.4)?;
//! assert!((wet.t() - 0.453035632e3).abs() < 5e-7);
//! assert_eq!(wet.region(), Region::Four);
//!
//! // Every inverse gives back the state it was made from: Table 5's liquid by (p,h),
//! // (h,s), (T,s) and (u,v), within what the tests ask ((h,s): T within 1e-8 K).
//! let liquid = State::from_pt(3e6, 300.0)?;
//! for back in [
//!     State::from_ph(3e6, liquid.h())?,
//!     State::from_hs(liquid.h(), liquid.s())?,
//!     State::from_ts(300.0, liquid.s())?,
//!     State::from_uv(liquid.u(), liquid.v())?,
//! ] {
//!     assert!((back.t() - 300.0).abs() < 1e-8 && (back.p() / 3e6 - 1.0).abs() < 1e-6);
//! }
//! // ... and the mixture by (p,h), (T,v) and (h,s): its quality to round-off.
//! for back in [
//!     State::from_ph(wet.p(), wet.h())?,
//!     State::from_tv(wet.t(), wet.v())?,
//!     State::from_hs(wet.h(), wet.s())?,
//! ] {
//!     assert!((back.x().unwrap() - 0.4).abs() < 1e-9);
//! }
//!
//! // Where a pair belongs to two states the error names both: liquid water at 300 K and
//! // 3 MPa has the enthalpy of a wet mixture of low quality at p_s(300 K) too.
//! assert!(matches!(
//!     State::from_th(300.0, liquid.h()),
//!     Err(Error::AmbiguousPressure { .. })
//! ));
//! # Ok(())
//! # }
//! ```
//!
//! The (u,v) flash a simulation calls every step, warm-started from the step before:
//!
//! ```
//! # fn main() -> Result<(), iapws97::Error> {
//! use iapws97::State;
//!
//! // Pore water at 20 °C and 0.1 MPa, heated at constant volume: (∂p/∂T)_v is about
//! // 0.451 MPa/K, so 1 kJ/kg (0.24 K) raises p by about 0.11 MPa.
//! let cold = State::from_pt(0.1e6, 293.15)?;
//! assert!((cold.dpdt_v() - 0.451e6).abs() < 0.01e6);
//! let heated = State::from_uv_warm(cold.u() + 1e3, cold.v(), &cold)?;
//! assert!((heated.t() - cold.t() - 0.239).abs() < 0.01);
//! assert!((heated.p() - cold.p() - 0.108e6).abs() < 0.01e6);
//! // The warm start changes the cost, not the state.
//! let again = State::from_uv(heated.u(), heated.v())?;
//! assert!((again.t() - heated.t()).abs() < 1e-9);
//! # Ok(())
//! # }
//! ```
//!
//! Any other pair the same way, here (p,h) through a throttle, where hot water flashes:
//!
//! ```
//! # fn main() -> Result<(), iapws97::Error> {
//! use iapws97::{Pair, Region, State};
//!
//! let mut water = State::from_pt(10e6, 550.0)?;
//! let h = water.h();
//! // Isenthalpic, from 10 MPa down to 1 MPa in steps of 0.1 MPa.
//! for step in 1..=90 {
//!     let p = 10e6 - 0.1e6 * f64::from(step);
//!     water = State::from_pair_warm(Pair::PH, p, h, &water)?;
//! }
//! // Below p_s(550 K) = 6.1 MPa the liquid boils; at 1 MPa, T_s = 453.035632 K (R7-97
//! // Table 36), and x = (h − h′)/(h″ − h′) = (1218.55 − 762.68)/(2777.12 − 762.68), with
//! // h′ and h″ of Eqs. 7 and 15 at (1 MPa, T_s) in kJ/kg: 0.2263.
//! assert_eq!(water.region(), Region::Four);
//! assert!((water.t() - 453.035632).abs() < 1e-6);
//! assert!((water.x().unwrap() - 0.2263).abs() < 1e-4);
//! assert!((water.x().unwrap() - State::from_ph(1e6, h)?.x().unwrap()).abs() < 1e-12);
//! # Ok(())
//! # }
//! ```
//!
//! # The regions
//!
//! R7-97 Figure 1, not to scale. C is the critical point (647.096 K, 22.064 MPa); the
//! saturation line, region 4, runs from 273.15 K (611.2 Pa) to C, through region 3 above
//! 623.15 K (16.53 MPa, where it meets B23); B23 (R7-97 Eq. 5) runs from there to
//! 863.15 K at 100 MPa. Region 5 ends at 50 MPa.
//!
//! ```text
//! p [MPa]
//!    100 +---------------------+---------------------+---------+
//!        |                     |                   /           |
//!        |                     |                 /   B23       |
//!        |                     |       3      /                |
//!     50 |         1           |           /                   +-----------------+
//!        |                     |        /                      |                 |
//! 22.064 |                     | C   /                         |                 |
//!        |                     |/ /                            |                 |
//!  16.53 |                _.-' +                               |        5        |
//!        |        4  _.-'                                      |                 |
//!        |      _.-'                     2                     |                 |
//!        | _.-'                                                |                 |
//!      0 +-----------------------------------------------------+-----------------+
//!     273.15                623.15                863.15    1073.15           2273.15  T [K]
//! ```
//!
//! | region | equation | where |
//! | --- | --- | --- |
//! | 1 | g(p,T), R7-97 Eq. 7 | 273.15–623.15 K, p_s(T) ≤ p ≤ 100 MPa (compressed liquid) |
//! | 2 | g(p,T), Eq. 15 (metastable vapour Eq. 18) | below p_s(T) up to 623.15 K, below the B23 line (Eq. 5) up to 863.15 K, and 863.15–1073.15 K; p ≤ 100 MPa |
//! | 3 | f(ρ,T), Eq. 28 | 623.15 K to B23, above the saturation line, p ≤ 100 MPa (near-critical) |
//! | 4 | p_s(T), T_s(p), Eqs. 30, 31 | the saturation line, 273.15 K to T_c = 647.096 K, and its mixtures |
//! | 5 | g(p,T), Eq. 32 | 1073.15–2273.15 K, p ≤ 50 MPa |
//!
//! A (p,T) on the saturation line below 623.15 K is the liquid of region 1. Two-phase
//! states are mixtures of the saturated phases, from Eqs. 7 and 15 at p_s(T) up to
//! 623.15 K and above it from Eq. 28 at the densities where it gives p_s(T) (bridged to
//! ρ_c within 0.1 mK of T_c, where Eq. 28's loop no longer reaches p_s(T)).
//!
//! # Which pair uses which equation
//!
//! The general solve is a safeguarded Newton–bisection on a function that is monotone
//! along the line it follows (u at fixed v as c_v > 0; h, s, u at fixed p as c_p > 0; h
//! at fixed s along an isentrope, in ln p), with an iteration cap and an
//! [`Error::NoConvergence`] for hitting it. The fast paths (Newton from a backward
//! equation or a warm state) have caps of 5 to 12 steps and hand over to the general
//! solve when they do not settle inside their region. "Solve in T" means that solve along the
//! isobar or isochore, each trial T a (p,T) or (T,v) state in whatever region it lands
//! in, so that it crosses region boundaries and the saturation line like any other T.
//!
//! | pair | regions 1, 2, 5 | region 3 | two-phase (region 4) | warm start |
//! | --- | --- | --- | --- | --- |
//! | (p,T) [`State::from_pt`] | Eq. 7, 15 or 32 directly | SR5-05's v(p,T), then Newton in ρ on Eq. 28's isotherm as a polynomial in δ and one evaluation of Eq. 28 where that passes p within 2e-13 of it (else Newton on Eq. 28, at most 4 steps); within 1 K and 1 MPa of C, or where Newton does not settle, a bracketed solve on the stable branch | — | — |
//! | (p,x), (T,x) [`State::from_px`], [`State::from_tx`] | — | — | T_s(p) by Eq. 31 and one Newton step on Eq. 30, or p_s(T) by Eq. 30; then the saturated phases. (p,x) reaches p_s(T_c) of Eq. 30, 0.32 mPa above p_c, so every mixture of (T,x) is found again | — |
//! | (T,v) [`State::from_tv`] | solve in p (region 1) or ln p (2, 5) on the Gibbs equation | Eq. 28 at ρ = 1/v directly | lever rule on the saturated volumes | Newton on the warm state's equation (region 3: none needed); a mixture's lever rule at T |
//! | (u,v) [`State::from_uv`], [`State::from_uv_warm`] | cold: Newton in (p,T) on Eq. 7 (v < 1.5 L/kg) or Eq. 15 (v > 5 L/kg) from a rough start, else solve in T over (T,v) states; warm: Newton in (p,T) on the warm state's equation, its first step from the warm state's derivatives | solve in T on Eq. 28 at ρ = 1/v | solve in T along the line at fixed v | `from_uv_warm`; the cold solve wherever the warm one leaves its region |
//! | (p,h), (p,s) [`State::from_ph`], [`State::from_ps`] | R7-97's backward T(p,h) (Eqs. 11, 22–24) or T(p,s) (Eqs. 13, 25–27), then Newton in T on Eq. 7 or 15; region 5 by Newton in T on Eq. 32 from the 1073.15 K state and its c_p; near a boundary, solve in T | SR3-03's T and v, then Newton in (ρ,T) on Eq. 28; near the line, solve in T and the same polish; within 0.1 % of p_c, where the isobar's states change branch across T_s(p) and T_c, a value the solve in T misses by damped Newton in (ρ,T) on Eq. 28 (also for (p,u) and (p,v)) | lever rule between the saturated phases at p (up to p_s(T_c)) | Newton in T (region 3: in (ρ,T)) on the warm state's equation; a mixture's lever rule at p, to 0.1 % below p_c |
//! | (p,u) [`State::from_pu`] | R7-97's backward T(p,h) (Eqs. 11, 22–24) at h ≈ u + p·v, then Newton in T on Eq. 7 or 15; region 5 by Newton in T on Eq. 32 from the 1073.15 K state; near a boundary, solve in T | solve in T, then Newton in (ρ,T) on Eq. 28 | lever rule | as (p,h) |
//! | (p,v) [`State::from_pv`] | above the 273.15 K liquid's volume, Newton in T at fixed p on Eq. 7 (in (T − T_m)² about a rough density maximum, from the parabola through it and the liquid at T_s(p) or 623.15 K), Eq. 15 or 32 (in ln T, from T = p·v/R), at most 8 steps, clear of the boundaries (0.2 K, a part in 10⁶ of p_s); else solve in T (started at p·v/R in the gas); in liquid water colder than its density maximum, [`Error::Ambiguous`] naming both temperatures | Newton in T on Eq. 28 at ρ = 1/v, clear of 623.15 K, B23, the saturation line and (by 1 K, 1 MPa) C; else as regions 1, 2, 5 | lever rule | as (p,h); a liquid only above 300 K |
//! | (h,s) [`State::from_hs`] | Newton in (p,T) on Eq. 7 (from SR2-01's p(h,s) and R7-97's T(p,h)), Eq. 15 (the same, in (ln p, T)) or Eq. 32 (from the ideal gas), at most 8 steps, accepted clear of the boundaries (0.2 K from 273.15 K, 623.15 K, B23, 1073.15 K; a part in 10⁶ of p_s; a part in 10⁹ inside the pressure limits); else solve in ln p of the (p,s) state's h along the isentrope, started from SR2-01's p(h,s); where it stops on the jump between two equations (623.15 K, B23, 1073.15 K, 100 MPa), Newton in (p,T) or (ρ,T) on each equation for the state beside it | Newton in (ρ,T) on Eq. 28 from SR4-04's p(h,s) and SR3-03's T(p,h), v(p,h), clear of the boundaries and (by 1 K, 1 MPa) C; else the general solve, started from SR4-04's p(h,s) | before the general solve (after the fast path's attempt, which no mixture passes): the T whose saturated phases give one quality from h and from s | Newton in (p,T) or (ρ,T) on the warm state's equation; a mixture's T by Newton along the saturation line from a second-order step in T on h − T·s (the line the mixture keeps: the phases' Gibbs-energy gap, ds/dT, dv/dT) |
//! | (T,h), (T,s), (T,u) [`State::from_th`], [`State::from_ts`], [`State::from_tu`] | the isotherm cut into pieces where the value is monotone in p; Newton in p (region 1) or ln p (2, 5) on the piece that reaches the value; [`Error::AmbiguousPressure`] where more than one does | the same, in ρ on Eq. 28 | lever rule at p_s(T) | Newton in p (region 3: ρ) on the warm state's equation, where p·(∂y/∂p)_T is at least 1e-5 of the value (a dilute gas's h and u hardly fix p); a liquid's (T,h) above 613.1 K, (T,s) and (T,u) above 277.5 K; a mixture's lever rule at p_s(T) (its (T,h) above the liquid's h at 100 MPa) |
//!
//! Every pair takes a warm start, [`State::from_pair_warm`] (and [`State::from_uv_warm`],
//! which it calls for (u,v)): from a single phase, Newton on the warm state's own
//! equation, in (p,T) on Eqs. 7, 15, 32 and in (ρ,T) on Eq. 28, a given p, T or (on Eq.
//! 28) v held exactly, its first step taken with the warm state's derivatives; from a
//! mixture, the saturated phases at the given p or T ((h,s): Newton in T along the
//! saturation line). The result is taken only clear of every boundary and where no other
//! state has the pair (the fast paths' margins, and the isotherms' and isobars' facts
//! above); elsewhere the general solve runs. The backward equations are starting points
//! only; each release's consistency with the basic equations is checked by the tests (for
//! example SR5-05 within 1e-5 in v outside its near-critical subregions,
//! `sr5_05::consistency_with_the_basic_equation`; SR3-03 within 25 mK and 1e-4 in v,
//! `sr3_03::backward_equations_are_consistent_with_the_basic_equation`).
//!
//! # Accuracy
//!
//! Direct evaluations are the release's equations in f64; the inverses are solved to
//! round-off. What the tests (`tests/it/`) assert:
//!
//! | what | tolerance | test |
//! | --- | --- | --- |
//! | Eqs. 7, 15, 18, 28, 32 against R7-97 Tables 5, 15, 18, 33, 42; Eqs. 30, 31 against Tables 35, 36; the backward equations against Tables 7, 9, 24, 29 | half a unit of the last printed digit (of 9 significant) | `verification::table5_region1` and its siblings |
//! | (p,T) through the region selection | Tables 5, 15, 42 to the printed digits; Table 33's ρ to what its printed p fixes, p back within 4e-13 | `verification::region_selection_reproduces_the_forward_tables` |
//! | (p,T) in region 3 | Eq. 28 at the density found gives p within 1e-12 of itself | `inverses::region3_inverses` |
//! | (p,T) within 1 mK below T_c | the phase of p's side of the line, ρ monotone in p | `near_critical::below_tc_the_density_is_the_phase_of_its_side_and_monotone_in_p` |
//! | (u,v) cold and warm, (T,v), (p,h), (p,s), (p,u), (p,v) | the pair's residuals within 1e-11·max(\|y\|, R·T), T within 1e-9 K ((p,v): or its conditioning where v hardly changes with T); 1500 proptest states a region, near C and near the triple point | `inverses::region1_inverses` … `near_critical_inverses`, `near_triple_inverses` |
//! | (h,s) | h and s within 1e-11 of their scales, T within 1e-8 K (1e-6 K for a mixture, whose T is ill-conditioned near the saturated liquid) | the same |
//! | every pair, from states on and a few ulps beside 623.15 K, B23, 1073.15 K, the saturation line and the critical point | back within 1e-9 (1e-4 across a boundary, where two equations give the state), or an ambiguity naming the state | `boundary_round_trips::every_pair_round_trips_on_and_beside_the_boundaries` |
//! | the basic equations of neighbouring regions on 623.15 K, B23, 1073.15 K and the saturation line | the largest differences in v, h, s, c_p, w and g reproduce the published actual inconsistencies (MPEI's WaterSteamPro tables; R7-97 §6.2 for Eq. 18) to their printed digits | `boundary_consistency::*` |
//! | (T,h), (T,s), (T,u) | T exact, the value within 1e-12 of its scale, p within 1e-9 of itself (or its conditioning by the value); every ambiguity names exactly the states a scan finds | `t_pairs::round_trips_on_a_grid_of_states` (over 4000 states), `t_pairs::region1_round_trips` …, `t_pairs::the_pairs_name_exactly_the_states_a_scan_finds` |
//! | every pair warm-started, one step (1e-12 to 1e-2 of each value) from a state anywhere or on a boundary, or from an unrelated state | the general solve's state: the same region, T within 1e-9 K, p within 1e-9 (or, where the pair fixes it badly, both states with the pair to 1e-10), h, s and x within 1e-9; or the same error | `warm::a_step_from_anywhere`, `warm::a_step_from_a_boundary`, `warm::a_jump_between_unrelated_states` |
//!
//! Two-phase states above 623.15 K add the conditioning of the saturated densities (Eq.
//! 28's round-off of about 2e-12 of p, carried into h, s and u). Across a region boundary
//! IF97's equations differ by the release's consistency tolerances, so an inverse near one
//! can return the state on the other side (the tests accept it within 0.1 K, with the
//! pair's values within 5e-5 to 1e-4); a target in the gap between two equations gets the boundary
//! state.
//!
//! # Speed
//!
//! Per call, from the side-by-side benchmark `crates/peer-bench/benches/if97.rs`:
//! criterion medians taken on 2026-12-13 on a 2-core Xeon shared with other work, so good
//! to about ±20 % (the warm 640 K mixtures the least of four medians, taken later beside a
//! study loading both cores; the region-3 and two-phase columns one run on 2026-12-14 on
//! the idle machine, the warm (u,v) at 640 K five rounds later that day beside other
//! work). The states are a liquid at 3 MPa and 300 K, a vapour at
//! 0.1 MPa and 500 K, R7-97 Table 33's 650 K and 500 kg/m³, 20 MPa and 1500 K, and mixtures
//! of quality 0.5 at 373.15 K and 640 K; (p,T) on Tables 5, 15, 33 and 42. Cold is the pair's
//! constructor on the state's values; warm is [`State::from_pair_warm`] (for (u,v)
//! [`State::from_uv_warm`]) one simulation step away (p and v by 1e-6 of themselves, T by
//! 1 mK, u and h by 10 J/kg, s by 0.01 J/(kg·K); (u,v) by 10 J/kg and 1e-9 of v), started
//! from the state. `crates/peer-bench/README.md` has the full table, with `seuif97` beside
//! each.
//!
//! | pair, cold / warm | region 1 | region 2 | region 3 | region 5 | two-phase, 373.15 K; 640 K |
//! | --- | --- | --- | --- | --- | --- |
//! | (p,T), seven properties (no start needed) | 73 ns–83 ns | 98 ns–114 ns | 192 ns–204 ns | 37 ns | — |
//! | (u,v) | 530 ns / 214 ns | 488 ns / 250 ns | 856 ns / 180 ns | 1.57 µs / 146 ns | 4.22 µs / 431 ns; 4.36 µs / 371 ns |
//! | (T,v) | 427 ns / 226 ns | 688 ns / 274 ns | 175 ns / 115 ns | 271 ns / 166 ns | 257 ns / 210 ns; 466 ns / 268 ns |
//! | (p,h) | 279 ns / 228 ns | 385 ns / 254 ns | 730 ns / 212 ns | 270 ns / 167 ns | 336 ns / 282 ns; 577 ns / 378 ns |
//! | (p,s) | 288 ns / 238 ns | 390 ns / 260 ns | 643 ns / 302 ns | 300 ns / 172 ns | 377 ns / 295 ns; 699 ns / 374 ns |
//! | (p,u) | 291 ns / 245 ns | 442 ns / 273 ns | 1.01 µs / 298 ns | 333 ns / 169 ns | 333 ns / 298 ns; 453 ns / 340 ns |
//! | (p,v) | 698 ns / 226 ns | 624 ns / 301 ns | 440 ns / 212 ns | 342 ns / 162 ns | 1.35 µs / 288 ns; 916 ns / 371 ns |
//! | (h,s) | 382 ns / 235 ns | 493 ns / 279 ns | 393 ns / 213 ns | 433 ns / 174 ns | 3.55 µs / 276 ns; 4.27 µs / 385 ns |
//! | (p,x); (T,x) | — | — | — | — | 282 ns / 280 ns, 461 ns / 316 ns; 198 ns / 223 ns, 310 ns / 306 ns |
//! | (T,h) | 1.60 µs / 334 ns (620 K, 20 MPa) | 1.29 µs / 266 ns | 3.04 µs / 290 ns | 401 ns / 171 ns | 475 ns / 300 ns; 1.28 µs / 234 ns |
//! | (T,s) | 785 ns / 232 ns (300 K, 3 MPa) | 1.13 µs / 288 ns | 2.95 µs / 238 ns | 398 ns / 165 ns | 485 ns / 201 ns; 1.30 µs / 223 ns |
//! | (T,u) | 934 ns / 232 ns (300 K, 3 MPa) | 1.36 µs / 280 ns | 1.59 µs / 219 ns | 402 ns / 172 ns | 493 ns / 200 ns; 1.55 µs / 223 ns |
//!
//! A warm call costs one to three evaluations of one basic equation in a single phase, and
//! one saturation in a mixture at a given p or T. Above 623.15 K every two-phase state
//! costs a solve of Eq. 28 for both saturated densities (Newton on Eq. 28's pressure along
//! the isotherm, then each phase evaluated once): cold from the auxiliary densities, in
//! three steps a phase; warm from the densities the warm mixture keeps, moved along the
//! saturation line, in one. So the 640 K mixtures take 0.22–0.39 µs warm. The warm (h,s)
//! in a mixture searches T along the saturation line from a second-order step, which
//! lands within Newton's tolerance: one saturation evaluation. The warm (u,v) flash in a
//! mixture is a solve in T along the isochore, a saturation per step (431 ns at
//! 373.15 K). Above 623.15 K its first step takes the mixture's energy alone (the density
//! solve, started from the kept densities too, and one of Eq. 28's six sums), its slope
//! from what the warm mixture keeps, so that one saturation is the answer where two were
//! (371 ns at 640 K; 531 ns before).
//! A saturation takes both phases' sums side by side, the same additions in the same
//! order, so that their two chains of additions overlap.
#![warn(missing_docs)]

/// The crate's version, as its manifest gives it (recorded in the outputs that use it).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

pub mod backward;
mod boundaries;
mod coef;
pub mod constants;
mod error;
mod flash;
mod isotherm;
mod pairs;
mod point;
mod region1;
mod region2;
mod region3;
mod region4;
mod region5;
mod saturation;
mod solve;
mod state;
pub mod transport;
mod warm;

pub use error::{Bound, Error, Pair, Quantity};
pub use pairs::{
    b2bc_enthalpy, b2bc_pressure, b23_pressure, b23_temperature, basic, saturation_pressure,
    saturation_temperature,
};
pub use state::{Region, State};
