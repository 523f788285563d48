//! Connected components: union-find, Hoshen–Kopelman labelling, trapped clusters.

mod labelling;
mod trapping;
mod union_find;

pub use labelling::{ComponentLabels, Connectivity, label_components};
pub use trapping::{
    DEFENDING_CONNECTIVITY, INVADING_CONNECTIVITY, SizeBin, TrappingStats, defending_clusters,
    log2_histogram,
};
pub(crate) use trapping::{trapped_mask_frame, trapping_and_mask_frame};
pub use union_find::UnionFind;
