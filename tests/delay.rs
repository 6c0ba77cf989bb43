//! The bottom-hole surface and the regenerative delay agree: in a run that only rotates
//! forward, the depth of cut read from the surface equals `U_b(t) - U_b(t - t_n)` with
//! `Phi_b(t) - Phi_b(t - t_n) = 2 pi / n`, found in a stored history of the whole run.

mod common;
use common::*;

/// `U_b` at angle `phi` from a history of `(Phi_b, U_b)` points increasing in angle.
fn depth_at(history: &[(f64, f64)], phi: f64) -> f64 {
    let k = history.partition_point(|p| p.0 <= phi);
    let (a, b) = (history[k - 1], history[k]);
    a.1 + (b.1 - a.1) * (phi - a.0) / (b.0 - a.0)
}

fn max_delay_mismatch(cells: i32) -> (f64, f64) {
    let mut p = params(true);
    p.solver.surface_cells = cells;
    let sector = 2.0 * std::f64::consts::PI / p.bit.blades as f64;
    let h = p.solver.step;
    let mut sim = constant(p, 415e3, rpm(120.0));
    let st = sim.stationary_now();
    // A hookload step makes a transient with strongly varying speed and ROP.
    sim.set_hookload(drillsim::InputSignal::constant(420e3))
        .unwrap();
    // Before t = 0 the bit drilled stationarily: that is the surface it starts on.
    let mut history: Vec<(f64, f64)> = (0..=2000)
        .rev()
        .map(|k| {
            let t = -(k as f64) * 1e-3;
            (st.speed * t, st.rop * t)
        })
        .collect();
    let (mut worst, mut mean_d, mut count) = (0.0f64, 0.0, 0.0);
    // 15 s of the transient, whatever the step.
    for _ in 0..(15.0 / h).round() as usize {
        let z = sim.state().position;
        let v = sim.state().velocity;
        let mid = (z[1] + 0.5 * h * v[1], z[0] + 0.5 * h * v[0]);
        sim.step().unwrap();
        let end = sim.state().position;
        assert!(
            end[1] > history.last().unwrap().0,
            "the run must turn forward only"
        );
        history.push((end[1], end[0]));
        let delayed = mid.1 - depth_at(&history, mid.0 - sector);
        let d = sim.outputs().depth_of_cut;
        worst = worst.max((d - delayed).abs());
        mean_d += d;
        count += 1.0;
    }
    let s = sim.running_summary();
    assert!(
        s.max_bit_speed - s.min_bit_speed > 0.2 * st.speed,
        "the run must not be stationary"
    );
    (worst, mean_d / count)
}

#[test]
fn depth_of_cut_from_the_surface_equals_the_delayed_position_difference() {
    let (coarse, d) = max_delay_mismatch(512);
    let (fine, _) = max_delay_mismatch(4096);
    // Within the surface's linear interpolation error, which falls with the cell size.
    assert!(fine < 1e-6 * d, "mismatch {fine:e} m for d = {d:e} m");
    assert!(
        fine < coarse,
        "refining the surface must not make it worse: {fine:e} vs {coarse:e}"
    );
    eprintln!("max |d_surface - d_delay|: {coarse:e} m (512 cells), {fine:e} m (4096 cells), mean d {d:e} m");
}
