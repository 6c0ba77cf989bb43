//! The ROP ceiling and the efficiency bound of a regulator against the BM (docs/analysis.md,
//! "Is almost double plausible?") at the interbedded study's operating point, as functions
//! of the wear-flat length: `cargo run --release --example wearflat_ceiling`.
//!
//! The stationary ROP with every wear-flat force removed is `W_0 / (W_0 - n a sigma l)`
//! times the stationary one (the cutting law and the damper `D_a V` are linear in `V`); no regulator
//! can beat an efficiency `e` by more than `1 / e`.
use drillsim::{InputSignal, Params, Simulation};

fn main() {
    println!("| rock | hookload (kN) | l (mm) | applied weight (kN) | wear-flat bound (kN) | stationary ROP (m/h) | ROP ceiling | stationary efficiency | efficiency bound |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for (rock, (epsilon, sigma, mu)) in [
        ("soft", (150e6, 150e6, 0.75)),
        ("hard", (200e6, 200e6, 1.0)),
    ] {
        for hookload in [420e3, 440e3] {
            for l in [0.3e-3, 0.6e-3, 0.8e-3, 1.0e-3, 1.2e-3] {
                let mut p = Params::default();
                p.regulator.enabled = false;
                (p.rock.epsilon, p.rock.sigma, p.rock.mu) = (epsilon, sigma, mu);
                p.bit.wearflat = l;
                let omega = 80.0 * std::f64::consts::PI / 30.0;
                let sim = Simulation::new(
                    p.clone(),
                    InputSignal::constant(hookload),
                    InputSignal::constant(omega),
                )
                .expect("valid parameters");
                let st = sim.stationary_now();
                // The applied weight W_0: the weight on bit plus what the axial damper takes.
                let weight = st.wob_cutting + st.wob_contact + st.wob_body + p.string.d_a * st.rop;
                let bound = p.bit.blades as f64 * p.bit.radius * sigma * l;
                let ceiling = if weight > bound {
                    weight / (weight - bound)
                } else {
                    f64::INFINITY
                };
                let efficiency = st.tob_cutting / (st.tob_cutting + st.tob_friction + st.tob_body);
                println!(
                    "| {rock} | {:.0} | {:.1} | {:.1} | {:.1} | {:.2} | {:.2} | {:.3} | {:.2} |",
                    hookload / 1e3,
                    l * 1e3,
                    weight / 1e3,
                    bound / 1e3,
                    st.rop * 3600.0,
                    ceiling,
                    efficiency,
                    1.0 / efficiency
                );
            }
        }
    }
}
