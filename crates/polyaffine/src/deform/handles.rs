//! Per-handle targets: a caller moves one handle group at a time
//! ([`Deformer::set_handle_transform`], [`Deformer::set_handle_positions`]) and solves with
//! [`Deformer::solve_current`], instead of assembling the flat target list of
//! [`Deformer::solve`] in [`Deformer::handle_vertices`] order itself.

use super::{Deformer, Solution};
use crate::error::{Error, Result};
use crate::mesh::Vec3;
use crate::setup::{HandleMotion, HandleTransform, ResolvedSetup};

/// The setup's targets for every handle vertex, handle by handle (the order of
/// [`Deformer::handle_vertices`]); an explicit position list must match its handle's size.
pub(super) fn setup_targets(setup: &ResolvedSetup, rest: &[Vec3]) -> Result<Vec<Vec3>> {
    for (k, h) in setup.handles.iter().enumerate() {
        if let HandleMotion::Positions(p) = &h.motion
            && p.len() != h.vertices.len()
        {
            return Err(Error::invalid_setup_key(
                format!("handles[{k}].positions"),
                format!(
                    "handle {k}: {} positions for {} vertices",
                    p.len(),
                    h.vertices.len()
                ),
            ));
        }
    }
    Ok(setup.handles.iter().flat_map(|h| h.targets(rest)).collect())
}

impl Deformer {
    /// The number of handle groups (the setup's `handles`, in order).
    pub fn num_handles(&self) -> usize {
        self.handle_ranges.len()
    }

    /// The vertices of handle `handle`, in setup order, or `None` if there is no such
    /// handle.
    pub fn handle(&self, handle: usize) -> Option<&[usize]> {
        self.handle_ranges
            .get(handle)
            .map(|r| &self.handle_vertices[r.clone()])
    }

    /// The current targets of all handle vertices (mesh units, in
    /// [`Deformer::handle_vertices`] order): the setup's at construction, then as changed by
    /// [`Deformer::set_handle_transform`] and [`Deformer::set_handle_positions`]. A plain
    /// [`Deformer::solve`] with other targets does not change them.
    pub fn handle_targets(&self) -> &[Vec3] {
        &self.handle_targets
    }

    /// Moves handle `handle` to `transform` applied to its *rest* positions (so successive
    /// calls do not compound); the other handles keep their current targets. Takes effect
    /// at the next [`Deformer::solve_current`]; no refactorization.
    pub fn set_handle_transform(
        &mut self,
        handle: usize,
        transform: &HandleTransform,
    ) -> Result<()> {
        let range = self.handle_range(handle)?;
        for i in range {
            let p = transform.apply(self.rest.positions[self.handle_vertices[i]]);
            self.handle_targets[i] = p;
        }
        Ok(())
    }

    /// Sets the targets of handle `handle`'s vertices directly (mesh units, in the order of
    /// [`Deformer::handle`]); the other handles keep their current targets.
    pub fn set_handle_positions(&mut self, handle: usize, positions: &[Vec3]) -> Result<()> {
        let range = self.handle_range(handle)?;
        if positions.len() != range.len() {
            return Err(Error::invalid_setup(format!(
                "handle {handle}: {} positions for {} vertices",
                positions.len(),
                range.len()
            )));
        }
        self.handle_targets[range].copy_from_slice(positions);
        Ok(())
    }

    /// [`Deformer::solve`] with the current [`Deformer::handle_targets`].
    pub fn solve_current(&mut self) -> Result<Solution> {
        let targets = self.handle_targets.clone();
        self.solve(&targets)
    }

    fn handle_range(&self, handle: usize) -> Result<std::ops::Range<usize>> {
        self.handle_ranges.get(handle).cloned().ok_or_else(|| {
            Error::invalid_setup(format!(
                "handle {handle} does not exist (the setup has {} handles)",
                self.handle_ranges.len()
            ))
        })
    }
}
