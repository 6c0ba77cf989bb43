//! Stability maps as the command line and the studies make them: the points on all cores
//! (`run`), their table (`table`) and their heatmaps (`heatmap`). The linear analysis of one
//! point is the core's `stability`.

pub mod heatmap;
pub mod run;
pub mod table;

pub use run::{stability_map, stability_map_until};
