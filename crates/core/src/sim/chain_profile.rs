//! The pipe along the hole at one instant (`docs/model.md` 17): each node's measured depth,
//! velocities, the tension and torque in the pipe below it and its share of the wall's
//! normal force, from the simulation's state.

use super::chain::collar_axial;
use super::Simulation;
use crate::model::coordinates::Coords;
use crate::model::pipe::WallModel;

/// One profile: node `j` of `0..=N` (0 the top node at the surface, `N` the top of the
/// collars at md `L`) in each vector.
#[derive(Debug, Clone, PartialEq)]
pub struct PipeProfile {
    /// Measured depth of the node, m.
    pub md: Vec<f64>,
    /// Angular velocity, rad/s (node 0: the top drive's).
    pub speed: Vec<f64>,
    /// Axial velocity, m/s (down).
    pub velocity: Vec<f64>,
    /// Effective tension in the element below the node (at the collars, the one above), N.
    pub tension: Vec<f64>,
    /// Torque in the element below the node (at the collars, the one above), N m.
    pub torque: Vec<f64>,
    /// The wall's normal force per length at the node, N/m: its share of its elements'
    /// forces at these tensions over the pipe length it stands for.
    pub normal_load: Vec<f64>,
    /// The node sticks to the wall (its slip exactly zero).
    pub stuck: Vec<bool>,
}

/// The profile's columns with their SI units, in [`PipeProfile::row`]'s order after the time.
pub const PROFILE_COLUMNS: [(&str, &str); 8] = [
    ("time", "s"),
    ("md", "m"),
    ("speed", "rad/s"),
    ("velocity", "m/s"),
    ("tension", "N"),
    ("torque", "N.m"),
    ("normal_load", "N/m"),
    ("stuck", ""),
];

impl PipeProfile {
    /// Node `j`'s numbers in [`PROFILE_COLUMNS`]' order after the time (stuck as 0 or 1).
    pub fn row(&self, j: usize) -> [f64; 7] {
        [
            self.md[j],
            self.speed[j],
            self.velocity[j],
            self.tension[j],
            self.torque[j],
            self.normal_load[j],
            f64::from(u8::from(self.stuck[j])),
        ]
    }
}

/// The rows of several profiles, `(time, profile)`, node by node in [`PROFILE_COLUMNS`]'
/// order: one long table.
pub fn profile_rows(profiles: &[(f64, PipeProfile)]) -> Vec<[f64; 8]> {
    let mut rows = Vec::new();
    for (t, p) in profiles {
        for j in 0..p.md.len() {
            let r = p.row(j);
            rows.push([*t, r[0], r[1], r[2], r[3], r[4], r[5], r[6]]);
        }
    }
    rows
}

impl Simulation {
    /// The pipe's profile now, `None` for the lumped string (`string.elements = 1`).
    pub fn profile(&self) -> Option<PipeProfile> {
        let chain = self.derived.chain.as_ref()?;
        let (c, s, m) = (&chain.model, &self.state.chain, &self.derived.model);
        let n = c.elements;
        let z = Coords::from(self.state.position);
        let body = m.body_velocities(&Coords::from(self.state.velocity));
        let omega_td = match self.derived.drive {
            Some(_) => self.state.drive.speed,
            None => self.state.topdrive_speed.at(self.state.time),
        };
        let x = |j: usize| {
            if j == n {
                collar_axial(&z)
            } else {
                s.axial_position[j]
            }
        };
        let theta = |j: usize| match j {
            0 => self.state.topdrive_angle,
            j if j == n => m.upper_angle(&z),
            j => s.angle[j - 1],
        };
        // Element `i` (1..N): its tension and torque.
        let tension = |i: usize| c.axial_stiffness * (x(i) - x(i - 1));
        let torque = |i: usize| c.torsional_stiffness * (theta(i - 1) - theta(i));
        let below = |j: usize| (j + 1).min(n);
        let element = c.pipe.length / n as f64;
        let normal = |j: usize| match &c.wall {
            Some(wall) if j >= 1 && j < n => {
                // Over the length the node's share stands for (the ends' a half more).
                wall.node_normal(j, n, tension) / WallModel::node_share(j, n, element, element)
            }
            _ => 0.0,
        };
        let nodes = 0..=n;
        let speed: Vec<f64> = nodes
            .clone()
            .map(|j| match j {
                0 => omega_td,
                j if j == n => body.upper_angular,
                j => s.angular_velocity[j - 1],
            })
            .collect();
        let velocity: Vec<f64> = nodes
            .clone()
            .map(|j| {
                if j == n {
                    body.upper_axial
                } else {
                    s.axial_velocity[j]
                }
            })
            .collect();
        Some(PipeProfile {
            md: nodes
                .clone()
                .map(|j| c.pipe.length * j as f64 / n as f64)
                .collect(),
            tension: nodes.clone().map(|j| tension(below(j))).collect(),
            torque: nodes.clone().map(|j| torque(below(j))).collect(),
            normal_load: nodes.clone().map(normal).collect(),
            stuck: nodes
                .map(|j| {
                    j >= 1 && j < n && c.wall.is_some() && speed[j] == 0.0 && velocity[j] == 0.0
                })
                .collect(),
            speed,
            velocity,
        })
    }
}
