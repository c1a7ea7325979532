//! The time-stamped transforms of one edge: a bounded, time-ordered buffer with lookups that
//! interpolate between neighbours.

use std::collections::VecDeque;

use frames3d::DTransform;

use crate::rigid::Rigid;

/// One stamp: the transform, and its rotation and translation where it is rigid.
#[derive(Clone, Debug)]
pub(crate) struct Stamp {
    pub(crate) time: f64,
    pub(crate) transform: DTransform,
    rigid: Option<Rigid>,
}

/// Why a time could not be answered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum TimeError {
    /// Before the earliest or after the latest stamp (the range kept).
    OutOfRange { earliest: f64, latest: f64 },
    /// Between two stamps, one of which is not rigid.
    NotRigid,
}

/// The stamps of one edge, oldest first, none older than `duration` before the newest.
#[derive(Clone, Debug)]
pub(crate) struct History {
    stamps: VecDeque<Stamp>,
    duration: f64,
}

impl History {
    /// An empty history keeping `duration` seconds (finite and positive, checked by the graph).
    pub(crate) fn new(duration: f64) -> Self {
        Self { stamps: VecDeque::new(), duration }
    }

    /// Adds `transform` at `time` (finite), replacing a stamp at the same time, and drops what
    /// falls out of the window. A time older than the window before the newest stamp is
    /// refused with the range kept.
    pub(crate) fn insert(&mut self, time: f64, transform: DTransform) -> Result<(), TimeError> {
        if let (Some(first), Some(last)) = (self.stamps.front(), self.stamps.back())
            && time < last.time - self.duration
        {
            return Err(TimeError::OutOfRange { earliest: first.time, latest: last.time });
        }
        let stamp = Stamp { time, transform, rigid: Rigid::from_transform(&transform) };
        // Stamps mostly arrive in order: look from the back.
        let i = self.stamps.partition_point(|s| s.time < time);
        match self.stamps.get_mut(i) {
            Some(s) if s.time == time => *s = stamp,
            _ => self.stamps.insert(i, stamp),
        }
        let newest = self.stamps.back().map_or(time, |s| s.time);
        while self.stamps.front().is_some_and(|s| s.time < newest - self.duration) {
            self.stamps.pop_front();
        }
        Ok(())
    }

    /// The earliest and the latest time kept (`None` when empty).
    pub(crate) fn range(&self) -> Option<(f64, f64)> {
        Some((self.stamps.front()?.time, self.stamps.back()?.time))
    }

    /// The transform at `time`: the stamp itself at a stamp's time, else the rigid
    /// interpolation of the two around it. No extrapolation.
    pub(crate) fn at(&self, time: f64) -> Result<DTransform, TimeError> {
        let Some((earliest, latest)) = self.range() else {
            return Err(TimeError::OutOfRange { earliest: f64::NAN, latest: f64::NAN });
        };
        if !(earliest..=latest).contains(&time) {
            return Err(TimeError::OutOfRange { earliest, latest });
        }
        let i = self.stamps.partition_point(|s| s.time < time);
        let after = &self.stamps[i];
        if after.time == time {
            return Ok(after.transform);
        }
        // earliest < time < after.time, so i ≥ 1.
        let before = &self.stamps[i - 1];
        let (Some(a), Some(b)) = (&before.rigid, &after.rigid) else {
            return Err(TimeError::NotRigid);
        };
        let s = (time - before.time) / (after.time - before.time);
        Ok(a.interpolate(b, s))
    }

    /// The stamps, oldest first.
    pub(crate) fn stamps(&self) -> impl Iterator<Item = &Stamp> {
        self.stamps.iter()
    }

    /// How many stamps are kept.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.stamps.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use frames3d::DVec3;

    fn shift(x: f64) -> DTransform {
        DTransform::translation(DVec3::new(x, 0.0, 0.0))
    }

    #[test]
    fn in_and_out_of_order_exact_and_between() {
        let mut h = History::new(10.0);
        for t in [1.0, 3.0, 2.0, 5.0] {
            h.insert(t, shift(t)).unwrap();
        }
        assert_eq!(h.range(), Some((1.0, 5.0)));
        assert_eq!(h.at(2.0).unwrap(), shift(2.0));
        let mid = h.at(4.0).unwrap().matrix().translation_part();
        assert!((mid.x - 4.0).abs() < 1e-15);
        assert_eq!(h.at(0.5), Err(TimeError::OutOfRange { earliest: 1.0, latest: 5.0 }));
        assert_eq!(h.at(5.5), Err(TimeError::OutOfRange { earliest: 1.0, latest: 5.0 }));
        h.insert(3.0, shift(30.0)).unwrap();
        assert_eq!(h.at(3.0).unwrap(), shift(30.0));
        assert_eq!(h.len(), 4);
    }

    #[test]
    fn the_window_is_bounded() {
        let mut h = History::new(2.0);
        for i in 0..100 {
            h.insert(f64::from(i) * 0.5, shift(0.0)).unwrap();
        }
        assert_eq!(h.range(), Some((47.5, 49.5)));
        assert_eq!(h.len(), 5);
        assert_eq!(h.insert(47.0, shift(0.0)), Err(TimeError::OutOfRange { earliest: 47.5, latest: 49.5 }));
        h.insert(47.5, shift(1.0)).unwrap();
    }

    #[test]
    fn interpolation_needs_rigid_neighbours() {
        let mut h = History::new(10.0);
        h.insert(0.0, DTransform::try_uniform_scaling(2.0).unwrap()).unwrap();
        h.insert(1.0, shift(1.0)).unwrap();
        assert_eq!(h.at(0.5), Err(TimeError::NotRigid));
        assert!(h.at(0.0).is_ok() && h.at(1.0).is_ok());
    }
}
