//! The oracle's performance measures over a window (docs/model.md 8): time integrals of
//! the steps whose midpoint lies in it, divided by its length.

/// What one step contributes.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepRecord {
    pub mid_time: f64,
    pub dt: f64,
    /// `U_b` at the step's end less at its start.
    pub drilled: f64,
    /// Cutting torque, the flats' friction torque, the body's torque.
    pub tc: f64,
    pub tf: f64,
    pub tbody: f64,
    /// Work the bit's forces took from the string in the step (cutting, flats, body).
    pub bit_work: f64,
    /// The cutters' work, and its negative part.
    pub cutting_work: f64,
    pub stuck: bool,
    pub off_bottom: bool,
    pub depth_of_cut: f64,
}

#[derive(Clone, Copy, Debug)]
pub struct Window {
    pub from: f64,
    pub to: f64,
    time: f64,
    drilled: f64,
    tc: f64,
    tf: f64,
    tbody: f64,
    bit_work: f64,
    cutting_returned: f64,
    stuck: f64,
    off_bottom: f64,
    max_depth_of_cut: f64,
}

/// A window's measures.
#[derive(Clone, Copy, Debug)]
pub struct Summary {
    pub duration: f64,
    pub avg_rop: f64,
    /// `<T_c> / (<T_c> + <T_f>)`, the flats' friction only.
    pub efficiency: f64,
    /// `<T_c> / (<T_c> + <T_f> + <T_body>)`: everything that does not cut.
    pub efficiency_all: f64,
    pub mse: f64,
    pub stick_fraction: f64,
    pub off_bottom_fraction: f64,
    pub cutting_returned: f64,
    pub max_depth_of_cut: f64,
}

impl Window {
    pub fn new(from: f64, to: f64) -> Self {
        Window {
            from,
            to,
            time: 0.0,
            drilled: 0.0,
            tc: 0.0,
            tf: 0.0,
            tbody: 0.0,
            bit_work: 0.0,
            cutting_returned: 0.0,
            stuck: 0.0,
            off_bottom: 0.0,
            max_depth_of_cut: f64::NEG_INFINITY,
        }
    }

    pub fn add(&mut self, r: &StepRecord) {
        if r.mid_time < self.from || r.mid_time > self.to {
            return;
        }
        self.time += r.dt;
        self.drilled += r.drilled;
        self.tc += r.tc * r.dt;
        self.tf += r.tf * r.dt;
        self.tbody += r.tbody * r.dt;
        self.bit_work += r.bit_work;
        self.cutting_returned += r.cutting_work.min(0.0);
        self.stuck += if r.stuck { r.dt } else { 0.0 };
        self.off_bottom += if r.off_bottom { r.dt } else { 0.0 };
        self.max_depth_of_cut = self.max_depth_of_cut.max(r.depth_of_cut);
    }

    pub fn summary(&self, radius: f64) -> Summary {
        let t = self.time;
        Summary {
            duration: t,
            avg_rop: self.drilled / t,
            efficiency: self.tc / (self.tc + self.tf),
            efficiency_all: self.tc / (self.tc + self.tf + self.tbody),
            mse: self.bit_work / (std::f64::consts::PI * radius * radius * self.drilled),
            stick_fraction: self.stuck / t,
            off_bottom_fraction: self.off_bottom / t,
            cutting_returned: self.cutting_returned,
            max_depth_of_cut: self.max_depth_of_cut,
        }
    }
}
