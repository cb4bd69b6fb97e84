//! Layer 2, the kinematics: rotations and frames ([`frame`], [`geom`]), the arm's DH model and
//! direct kinematics ([`dk`]), the axis coupling (`coupling`) and the input domain every entry
//! point accepts ([`domain`]). The inverse kinematics is its own folder, `ik/`.

pub(crate) mod coupling;
pub mod dk;
pub mod domain;
pub mod frame;
pub mod geom;
