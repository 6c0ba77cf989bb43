//! The checks across parameters, and the models the checks build from them: the rock
//! surface's formation and the distributed pipe. Apart from `params`, so that the parameters
//! need nothing of the models built from them (no import circle: the formation and the pipe
//! read the parameters, and only this file reads both).

use super::formation::{Formation, Rock};
use super::params::{invalid, Params};
use super::pipe::ChainModel;
use super::profile::Profile;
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
        // The distributed string's own checks: the collars' remaining mass and inertia.
        // The explicit step's limit is the simulation's check (`pipe::check_explicit_step`):
        // the linearization takes no time steps.
        ChainModel::new(self)?;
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
