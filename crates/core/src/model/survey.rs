//! The well's trajectory from its survey (`docs/model.md` 17): stations `[md, inclination,
//! azimuth]` joined by the minimum-curvature method, each interval a circular arc in the
//! plane of its end tangents. Plain geometry: the tangent at any measured depth, and what the
//! soft-string normal force needs of an interval of the hole.
//!
//! Frame: `x` north, `y` east, `z` down; the tangent at inclination `i` and azimuth `a` is
//! `(sin i cos a, sin i sin a, cos i)`.

use crate::error::Error;
use nalgebra::Vector3;

/// One survey station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Measured depth from the surface, m.
    pub md: f64,
    /// Inclination from the vertical, rad.
    pub inclination: f64,
    /// Azimuth, rad.
    pub azimuth: f64,
}

/// A parsed survey: at least two stations, `md` strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Survey {
    stations: Vec<Station>,
    tangents: Vec<Vector3<f64>>,
    /// Dogleg angle of each interval, rad.
    doglegs: Vec<f64>,
}

fn tangent(inclination: f64, azimuth: f64) -> Vector3<f64> {
    let (si, ci) = inclination.sin_cos();
    let (sa, ca) = azimuth.sin_cos();
    Vector3::new(si * ca, si * sa, ci)
}

/// The angle between two unit vectors, accurate at small and large angles.
fn angle_between(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    2.0 * (a - b).norm().atan2((a + b).norm())
}

impl Survey {
    /// The survey of `well.survey`, JSON `[[md, inclination, azimuth], ...]`: `None` when
    /// empty (an empty string or `[]`). Errors name the station and the field.
    pub fn parse(text: &str) -> Result<Option<Survey>, Error> {
        if text.trim().is_empty() {
            return Ok(None);
        }
        let bad = |field: String, message: String| Error::Scenario { field, message };
        let rows: Vec<Vec<f64>> = serde_json::from_str(text).map_err(|e| {
            bad(
                "well.survey".into(),
                format!("must be JSON [[md, inclination, azimuth], ...] (m, rad, rad): {e}"),
            )
        })?;
        if rows.is_empty() {
            // `[]` says what the empty string says: no survey.
            return Ok(None);
        }
        if rows.len() < 2 {
            return Err(bad(
                "well.survey".into(),
                format!(
                    "needs at least two stations, not {}: the minimum-curvature method joins \
                     stations",
                    rows.len()
                ),
            ));
        }
        let mut stations: Vec<Station> = Vec::with_capacity(rows.len());
        for (i, row) in rows.iter().enumerate() {
            let field = format!("well.survey[{i}]");
            if row.len() != 3 || !row.iter().all(|x| x.is_finite()) {
                return Err(bad(
                    field,
                    "must be three finite numbers [md, inclination, azimuth] (m, rad, rad)".into(),
                ));
            }
            let s = Station {
                md: row[0],
                inclination: row[1],
                azimuth: row[2],
            };
            if s.md < 0.0 {
                return Err(bad(
                    format!("{field}[0]"),
                    format!("md {} m is above the surface (md >= 0)", s.md),
                ));
            }
            if let Some(prev) = stations.last() {
                if s.md <= prev.md {
                    return Err(bad(
                        format!("{field}[0]"),
                        format!(
                            "md {} m must exceed the station above's {} m (strictly increasing)",
                            s.md, prev.md
                        ),
                    ));
                }
            }
            if !(0.0..=std::f64::consts::PI).contains(&s.inclination) {
                return Err(bad(
                    format!("{field}[1]"),
                    format!("inclination {} rad is outside [0, pi]", s.inclination),
                ));
            }
            stations.push(s);
        }
        let tangents: Vec<_> = stations
            .iter()
            .map(|s| tangent(s.inclination, s.azimuth))
            .collect();
        let doglegs: Vec<f64> = tangents
            .windows(2)
            .map(|t| angle_between(&t[0], &t[1]))
            .collect();
        // Opposite tangents leave the arc between them without a plane: every great circle
        // joins them, and near it the round-off picks one.
        if let Some(i) = doglegs
            .iter()
            .position(|&b| b > std::f64::consts::PI - 1e-6)
        {
            return Err(bad(
                format!("well.survey[{}]", i + 1),
                format!(
                    "turns the hole round by {:.6} rad from the station above: between opposite \
                     directions the minimum-curvature arc has no plane (add a station between \
                     them)",
                    doglegs[i]
                ),
            ));
        }
        Ok(Some(Survey {
            stations,
            tangents,
            doglegs,
        }))
    }

    /// The stations.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }

    /// Measured depth of the last station, m.
    pub fn end(&self) -> f64 {
        self.stations.last().expect("two stations").md
    }

    /// True when every station is vertical: the hole is straight down.
    pub fn is_vertical(&self) -> bool {
        self.stations.iter().all(|s| s.inclination == 0.0)
    }

    /// The unit tangent at measured depth `md`: on the arc of its interval; above the first
    /// station the first station's (a straight hole to the surface), below the last the
    /// last's.
    pub fn tangent(&self, md: f64) -> Vector3<f64> {
        let s = &self.stations;
        if md <= s[0].md {
            return self.tangents[0];
        }
        let i = s.partition_point(|st| st.md <= md);
        if i >= s.len() {
            return *self.tangents.last().expect("two stations");
        }
        let (a, b) = (&self.tangents[i - 1], &self.tangents[i]);
        let u = (md - s[i - 1].md) / (s[i].md - s[i - 1].md);
        let beta = self.doglegs[i - 1];
        // The arc's tangent turns at a constant rate from `a` to `b` (spherical
        // interpolation); a straight interval keeps its direction.
        let t = if beta < 1e-9 {
            a * (1.0 - u) + b * u
        } else {
            (a * ((1.0 - u) * beta).sin() + b * (u * beta).sin()) / beta.sin()
        };
        t.normalize()
    }

    /// The inclination at `md`, rad.
    pub fn inclination(&self, md: f64) -> f64 {
        let t = self.tangent(md);
        t.xy().norm().atan2(t.z)
    }
}

/// What the soft-string normal force needs of one interval `[top, bottom]` of the hole, for a
/// string of buoyed weight `weight` per length in it: with `a` the change of the tangent
/// over the interval and `c` the weight's part normal to the hole, the wall's force on the
/// interval is `|T a + c|` at the effective tension `T` (`docs/model.md` 17), stored as the
/// three products that form it: `sqrt(T^2 aa + 2 T ac + cc)`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NormalLoad {
    /// `|a|^2`, 1.
    pub aa: f64,
    /// `a . c`, N.
    pub ac: f64,
    /// `|c|^2`, N^2.
    pub cc: f64,
}

impl NormalLoad {
    /// The interval's load from the survey: `a` the tangent's change (its part normal to
    /// the midpoint's tangent), `c = weight (bottom - top) (g - (g . t) t)` with `g` down and
    /// `t` the midpoint's tangent.
    pub fn of_interval(survey: &Survey, top: f64, bottom: f64, weight: f64) -> NormalLoad {
        let t = survey.tangent(0.5 * (top + bottom));
        let normal_part = |v: Vector3<f64>| v - t * t.dot(&v);
        let a = normal_part(survey.tangent(bottom) - survey.tangent(top));
        let c = normal_part(Vector3::z()) * (weight * (bottom - top));
        NormalLoad {
            aa: a.norm_squared(),
            ac: a.dot(&c),
            cc: c.norm_squared(),
        }
    }

    /// True when the interval presses on no wall at any tension (straight and vertical).
    pub fn is_zero(&self) -> bool {
        self.aa == 0.0 && self.ac == 0.0 && self.cc == 0.0
    }

    /// The wall's normal force on the interval at effective tension `tension`, N.
    #[inline]
    pub fn force(&self, tension: f64) -> f64 {
        (tension * (tension * self.aa + 2.0 * self.ac) + self.cc)
            .max(0.0)
            .sqrt()
    }
}
