//! The models of the thesis case study, each written as energies in the `lagrangian!`
//! language (never as hand-copied equations).

pub mod catalog;
pub mod chains;
pub mod head_neck4;
pub mod head_neck6;
pub mod theta_h1;

pub use catalog::{CatalogEntry, CATALOG};
pub use chains::{Chain1, Chain2, Chain3, Chain4};
pub use head_neck4::{HeadNeck4, HeadNeck4Parameters, HeadNeck4Required};
pub use head_neck6::{
    HeadNeck4Exact, HeadNeck4ExactParameters, HeadNeck4ExactRequired, HeadNeck6,
    HeadNeck6Parameters, HeadNeck6Required,
};
pub use theta_h1::{ThetaH1, ThetaH1Parameters, ThetaH1Required};
