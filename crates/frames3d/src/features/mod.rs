//! Optional integrations, one file each (as glam lays out its `features/`): each compiles only
//! with its cargo feature and adds trait impls, nothing else.

#[cfg(feature = "approx")]
mod impl_approx;
#[cfg(feature = "bytemuck")]
mod impl_bytemuck;
#[cfg(feature = "glam")]
mod impl_glam;
#[cfg(feature = "mint")]
mod impl_mint;
#[cfg(feature = "nalgebra")]
mod impl_nalgebra;
#[cfg(feature = "serde")]
mod impl_serde;
