//! The checks across parameters, and the models the checks build from them: the rock
//! surface's formation and the distributed pipe. Apart from `params`, so that the parameters
//! need nothing of the models built from them (no import circle: the formation and the pipe
//! read the parameters, and only this file reads both).

use super::formation::{Formation, Rock};
use super::params::{invalid, Params};
use super::pipe::ChainModel;
use super::profile::Profile;
use super::survey::Survey;
use crate::error::Error;

impl Params {
    /// The checks that involve more than one parameter or a document (each parameter's
    /// own range is checked from the variable table first, by `Params::validate`).
    pub fn check_relations(&self) -> Result<(), Error> {
        if self.mud_density >= self.string.steel_density {
            return Err(invalid(
                "mud.density",
                self.mud_density,
                "must be below string.steel_density (the string would float)",
            ));
        }
        if self.bit.wear_coefficient > 0.0 && self.bit.wearflat == 0.0 {
            return Err(invalid(
                "bit.wearflat",
                self.bit.wearflat,
                "must be positive when bit.wear_coefficient > 0: a sharp cutter's flats carry no \
                 load, so they never start to wear (docs/model.md 12)",
            ));
        }
        Profile::from_params(self.bit.profile, &self.bit.profile_table)?;
        Formation::from_params(self)?;
        if self.pipe.inner_diameter >= self.pipe.outer_diameter {
            return Err(invalid(
                "pipe.inner_diameter",
                self.pipe.inner_diameter,
                "must be below pipe.outer_diameter",
            ));
        }
        self.check_survey()?;
        // The distributed string's own checks: the collars' remaining mass and inertia.
        // The explicit step's limit is the simulation's check (`pipe::check_explicit_step`):
        // the linearization takes no time steps.
        ChainModel::new(self)?;
        Ok(())
    }
}

impl Params {
    /// The survey's checks across parameters (`docs/model.md` 17); its stations' own are
    /// `Survey::parse`'s.
    fn check_survey(&self) -> Result<(), Error> {
        let w = &self.well;
        let Some(survey) = Survey::parse(&w.survey)? else {
            // Without a survey the coefficients take no effect (a warning says so).
            return Ok(());
        };
        if w.mu_kinetic > w.mu_static {
            return Err(invalid(
                "well.mu_kinetic",
                w.mu_kinetic,
                &format!(
                    "must not exceed well.mu_static = {}: a sliding node rubs at most as hard \
                     as a sticking one holds",
                    w.mu_static
                ),
            ));
        }
        if w.inclination != 0.0 {
            return Err(invalid(
                "well.inclination",
                w.inclination,
                "must be 0 with a well.survey: the survey sets the inclination at the bit",
            ));
        }
        let bit = super::well::bit_md(self);
        if survey.end() < bit {
            return Err(Error::Scenario {
                field: "well.survey".into(),
                message: format!(
                    "ends at md {} m, above the bit at {} m (pipe.length + well.bha_length): \
                     the survey must reach the bit",
                    crate::numbers::G(survey.end()),
                    crate::numbers::G(bit)
                ),
            });
        }
        Ok(())
    }
}

// Here and not in `formation`, so that the formation needs nothing of the parameters.
impl Formation {
    /// The formation of the parameters: homogeneous `rock.*` when `formation` is empty,
    /// else the layered formation its JSON describes (under `rock.*`, for `bit.profile` and
    /// `bit.height`). Errors name the layer and the field.
    pub fn from_params(params: &Params) -> Result<Formation, Error> {
        let above = Rock {
            epsilon: params.rock.epsilon,
            sigma: params.rock.sigma,
            mu: params.rock.mu,
            abrasiveness: params.rock.abrasiveness,
        };
        if params.formation.trim().is_empty() {
            return Ok(Formation::Homogeneous(above));
        }
        let profile = Profile::from_params(params.bit.profile, &params.bit.profile_table)?;
        Formation::parse(&params.formation, above, profile, params.bit.height)
    }
}
