//! The bit profile `z = b f(rho)` (`docs/model.md` 5): the height of the cutting edge above the
//! bit tip at dimensionless radius `rho = r / a`, with `f(0) = 0`, `f(1) = 1`, monotone.
//!
//! What the layer laws need is its generalized inverse `G(y) = sup{rho in [0, 1] : f(rho) <= y}`
//! (0 for `y < 0`): the blade points whose height lies in `(A, B]` are the radii
//! `(G(A), G(B)]`. With it a flat profile (all of the blade at the tip) needs no special case.

use crate::error::Error;
use serde::{Deserialize, Serialize};

/// A bit profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Profile {
    /// `f = 0` except at the gauge: the whole bit changes layer at once.
    Flat,
    /// `f = rho`.
    Cone,
    /// `f = rho^2`.
    Parabola,
    /// Piecewise linear through `(rho, f)` points from `(0, 0)` to `(1, 1)`, `rho`
    /// increasing and `f` not decreasing.
    Table(Vec<(f64, f64)>),
}

impl Profile {
    /// The profile of `bit.profile` (0 flat, 1 cone, 2 parabola, 3 table) and, for a table,
    /// `bit.profile_table` as JSON `[[rho, f], ...]`.
    pub fn from_params(kind: i32, table: &str) -> Result<Profile, Error> {
        match kind {
            0 => Ok(Profile::Flat),
            1 => Ok(Profile::Cone),
            2 => Ok(Profile::Parabola),
            3 => Profile::parse_table(table),
            _ => Err(Error::InvalidParameter {
                name: "bit.profile".into(),
                value: kind as f64,
                reason:
                    "must be 0 (flat), 1 (cone), 2 (parabola) or 3 (table in bit.profile_table)"
                        .into(),
            }),
        }
    }

    fn parse_table(text: &str) -> Result<Profile, Error> {
        let bad = |field: String, message: &str| Error::Scenario {
            field,
            message: message.to_string(),
        };
        let rows: Vec<Vec<f64>> = serde_json::from_str(text).map_err(|e| {
            bad(
                "bit.profile_table".into(),
                &format!("must be JSON [[rho, f], ...]: {e}"),
            )
        })?;
        let mut points = Vec::with_capacity(rows.len());
        for (i, row) in rows.iter().enumerate() {
            let field = format!("bit.profile_table[{i}]");
            if row.len() != 2 || !row.iter().all(|x| x.is_finite()) {
                return Err(bad(field, "must be a pair of finite numbers [rho, f]"));
            }
            let (rho, f) = (row[0], row[1]);
            if let Some(&(r0, f0)) = points.last() {
                if rho <= r0 {
                    return Err(bad(field, "rho must increase from row to row"));
                }
                if f < f0 {
                    return Err(bad(
                        field,
                        "f must not decrease (the profile must be monotone)",
                    ));
                }
            }
            points.push((rho, f));
        }
        if points.len() < 2
            || points[0] != (0.0, 0.0)
            || *points.last().expect("two points") != (1.0, 1.0)
        {
            return Err(bad(
                "bit.profile_table".into(),
                "must run from [0, 0] to [1, 1]",
            ));
        }
        Ok(Profile::Table(points))
    }

    /// `G(y) = sup{rho : f(rho) <= y}`: 0 below 0, 1 from 1 on.
    #[inline]
    pub fn radius_below(&self, y: f64) -> f64 {
        if y < 0.0 {
            return 0.0;
        }
        if y >= 1.0 {
            return 1.0;
        }
        match self {
            Profile::Flat => 1.0,
            Profile::Cone => y,
            Profile::Parabola => y.sqrt(),
            Profile::Table(points) => {
                // Last segment whose start lies at or below y; f is flat where f0 == f1.
                let k = points.partition_point(|p| p.1 <= y);
                let (r0, f0) = points[k - 1];
                let (r1, f1) = points[k];
                r0 + (r1 - r0) * (y - f0) / (f1 - f0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_the_built_in_profiles() {
        assert_eq!(Profile::Cone.radius_below(0.25), 0.25);
        assert_eq!(Profile::Parabola.radius_below(0.25), 0.5);
        assert_eq!(Profile::Flat.radius_below(0.0), 1.0);
        assert_eq!(Profile::Flat.radius_below(-1e-300), 0.0);
        for p in [Profile::Flat, Profile::Cone, Profile::Parabola] {
            assert_eq!(p.radius_below(-0.1), 0.0);
            assert_eq!(p.radius_below(1.0), 1.0);
        }
    }

    #[test]
    fn a_table_inverts_piecewise_and_a_bad_one_names_its_row() {
        let t = Profile::from_params(3, "[[0,0],[0.5,0.5],[0.8,0.5],[1,1]]").unwrap();
        assert!((t.radius_below(0.25) - 0.25).abs() < 1e-15);
        // On the flat part f = 0.5 the sup is the far end of the flat.
        assert_eq!(t.radius_below(0.5), 0.8);
        assert!((t.radius_below(0.75) - 0.9).abs() < 1e-15);
        let field = |text: &str| match Profile::from_params(3, text) {
            Err(Error::Scenario { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        assert_eq!(
            field("[[0,0],[0.5,0.6],[0.4,0.7],[1,1]]"),
            "bit.profile_table[2]"
        );
        assert_eq!(
            field("[[0,0],[0.5,0.6],[0.6,0.4],[1,1]]"),
            "bit.profile_table[2]"
        );
        assert_eq!(field("[[0,0],[0.5,0.6]]"), "bit.profile_table");
        assert_eq!(field("[[0,0],[0.5],[1,1]]"), "bit.profile_table[1]");
        assert_eq!(field("nonsense"), "bit.profile_table");
    }
}
