//! Observables of a displacement pattern: saturation, breakthrough, front, fingers,
//! interface, wetting films, detached fragments.

mod breakthrough;
mod films;
mod fingers;
mod fragments;
mod front;
mod interface;
mod saturation;

pub use breakthrough::{breakthrough, inlet_connected_invader};
pub(crate) use breakthrough::{breakthrough_frame, inlet_connected_frame};
pub use films::{FilmLayer, FilmStats, film_law_fill, films};
pub(crate) use fingers::fingers_frame;
pub use fingers::{FingerStats, finger_count};
pub(crate) use fragments::fragments_frame;
pub use fragments::{
    BREAKUP_PARTICLE_CAPILLARY, BREAKUP_PARTICLE_WEBER, FragmentStats, UNRESOLVED_FRAGMENT_CELLS,
    fragments,
};
pub use front::{FrontStats, front};
pub(crate) use front::{front_frame, invaded_zone};
pub use interface::{InterfaceStats, interface};
pub(crate) use saturation::profile_frame;
pub use saturation::{SaturationProfile, saturation, saturation_profile};
