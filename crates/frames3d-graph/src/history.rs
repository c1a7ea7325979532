//! The time-stamped transforms of one edge: a bounded, time-ordered buffer with lookups that
//! interpolate between neighbours.

use std::collections::VecDeque;

use frames3d::DTransform;

use crate::prefetch::prefetch;
use crate::rigid::{Pose, Rigid, STAMP_TOLERANCE};

/// One stamp's transform. A rigid one is kept as its rotation and translation (as tf2 keeps
/// it: 64 bytes, and what interpolation needs), any other as itself.
#[derive(Clone, Debug)]
enum Value {
    Rigid(Rigid),
    General(Box<DTransform>),
}

impl Value {
    fn new(t: DTransform) -> Self {
        match Rigid::from_transform(&t, STAMP_TOLERANCE) {
            Some(r) => Self::Rigid(r),
            None => Self::General(Box::new(t)),
        }
    }

    fn pose(&self) -> Pose {
        match self {
            Self::Rigid(r) => Pose::Rigid(r.affine()),
            Self::General(t) => Pose::General(**t),
        }
    }
}

/// Why a time could not be answered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum TimeError {
    /// Before the earliest or after the latest stamp (the range kept).
    OutOfRange { earliest: f64, latest: f64 },
    /// Between two stamps, one of which is not rigid.
    NotRigid,
}

/// The stamps of one edge, oldest first, none older than `duration` before the newest. The
/// times are an array of their own, 8 bytes a stamp, so that finding a time touches few cache
/// lines even with thousands of stamps.
#[derive(Clone, Debug)]
pub(crate) struct History {
    times: VecDeque<f64>,
    values: VecDeque<Value>,
    duration: f64,
}

impl History {
    /// An empty history keeping `duration` seconds (finite and positive, checked by the graph).
    pub(crate) fn new(duration: f64) -> Self {
        Self { times: VecDeque::new(), values: VecDeque::new(), duration }
    }

    /// The index of the first stamp at or after `time` (`len` if none): a guess from the times'
    /// spread (stamps usually come at a steady rate), then steps outwards, doubling, and a
    /// binary search in the last step.
    fn search(&self, time: f64) -> usize {
        let n = self.times.len();
        let (Some(&first), Some(&last)) = (self.times.front(), self.times.back()) else {
            return 0;
        };
        if time <= first {
            return 0;
        }
        if time > last {
            return n;
        }
        // first < time ≤ last: the answer is in 1..n.
        let guess = Self::guess(time, first, last, n);
        let (mut lo, mut hi);
        if self.times[guess] < time {
            // The answer is after guess: gallop up.
            let mut step = 1;
            lo = guess;
            loop {
                hi = (lo + step).min(n - 1);
                if self.times[hi] >= time || hi == n - 1 {
                    break;
                }
                lo = hi;
                step *= 2;
            }
        } else {
            // times[guess] ≥ time: the answer is at or before guess: gallop down.
            let mut step = 1;
            hi = guess;
            loop {
                lo = hi.saturating_sub(step);
                if self.times[lo] < time {
                    break;
                }
                hi = lo;
                step *= 2;
            }
        }
        // times[lo] < time ≤ times[hi].
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if self.times[mid] < time { lo = mid } else { hi = mid }
        }
        hi
    }

    /// Where the stamps at `time` are likely to be, for `first < time ≤ last` of `n` stamps: as
    /// if they came at a steady rate.
    #[inline]
    fn guess(time: f64, first: f64, last: f64, n: usize) -> usize {
        let guess = ((time - first) / (last - first) * (n - 1) as f64) as usize;
        guess.clamp(1, n - 1)
    }

    /// Asks for the memory [`at`](Self::at) will read first (the times and stamps around its
    /// guess), so that the histories of a path's edges come from memory together rather
    /// than one after another.
    pub(crate) fn prefetch(&self, time: f64) {
        let n = self.times.len();
        if let (Some(&first), Some(&last)) = (self.times.front(), self.times.back())
            && first < time
            && time <= last
        {
            let i = Self::guess(time, first, last, n);
            prefetch(&self.times[i]);
            prefetch(&self.values[i - 1]);
            prefetch(&self.values[i]);
        }
    }

    /// Adds `transform` at `time` (finite), replacing a stamp at the same time, and drops what
    /// falls out of the window. A time older than the window before the newest stamp is
    /// refused with the range kept.
    pub(crate) fn insert(&mut self, time: f64, transform: DTransform) -> Result<(), TimeError> {
        if let Some((earliest, latest)) = self.range()
            && time < latest - self.duration
        {
            return Err(TimeError::OutOfRange { earliest, latest });
        }
        let value = Value::new(transform);
        // Stamps mostly arrive in order: a new latest goes at the back.
        if self.times.back().is_none_or(|&last| time > last) {
            self.times.push_back(time);
            self.values.push_back(value);
        } else {
            let i = self.search(time);
            if self.times[i] == time {
                self.values[i] = value;
            } else {
                self.times.insert(i, time);
                self.values.insert(i, value);
            }
        }
        let newest = self.times.back().copied().unwrap_or(time);
        while self.times.front().is_some_and(|&t| t < newest - self.duration) {
            self.times.pop_front();
            self.values.pop_front();
        }
        Ok(())
    }

    /// The earliest and the latest time kept (`None` when empty).
    pub(crate) fn range(&self) -> Option<(f64, f64)> {
        Some((*self.times.front()?, *self.times.back()?))
    }

    /// The transform at `time`: the stamp itself at a stamp's time, else the rigid
    /// interpolation of the two around it. No extrapolation.
    pub(crate) fn at(&self, time: f64) -> Result<Pose, TimeError> {
        let Some((earliest, latest)) = self.range() else {
            return Err(TimeError::OutOfRange { earliest: f64::NAN, latest: f64::NAN });
        };
        if !(earliest..=latest).contains(&time) {
            return Err(TimeError::OutOfRange { earliest, latest });
        }
        let i = self.search(time);
        if self.times[i] == time {
            return Ok(self.values[i].pose());
        }
        // earliest < time < times[i], so i ≥ 1.
        let (t0, t1) = (self.times[i - 1], self.times[i]);
        let (Value::Rigid(a), Value::Rigid(b)) = (&self.values[i - 1], &self.values[i]) else {
            return Err(TimeError::NotRigid);
        };
        // `t1 − t0` is finite: no two stamps are kept further apart than the cache's duration.
        Ok(Pose::Rigid(a.interpolate(b, (time - t0) / (t1 - t0)).affine()))
    }

    /// The stamps, oldest first, as `(time, transform)`.
    pub(crate) fn stamps(&self) -> impl Iterator<Item = (f64, DTransform)> + '_ {
        // A stored stamp came with its finite inverse: each converts.
        self.times.iter().zip(&self.values).filter_map(|(&t, v)| Some((t, v.pose().transform()?)))
    }

    /// How many stamps are kept.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.times.len()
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
    fn prefetching_reads_only_what_is_there() {
        // Any history, any time (before, at, between, after the stamps, NaN): no index
        // outside the buffers, and `at` answers as before.
        for n in 0..5 {
            let mut h = History::new(10.0);
            for k in 0..n {
                h.insert(f64::from(k), shift(f64::from(k))).unwrap();
            }
            for time in [-1.0, 0.0, 0.5, 1.0, 2.5, 3.0, 4.0, 9.0, f64::NAN, f64::INFINITY] {
                let answer = || format!("{:?}", h.at(time).map(|p| p.transform()));
                let before = answer();
                h.prefetch(time);
                assert_eq!(answer(), before);
            }
        }
    }

    #[test]
    fn in_and_out_of_order_exact_and_between() {
        let mut h = History::new(10.0);
        for t in [1.0, 3.0, 2.0, 5.0] {
            h.insert(t, shift(t)).unwrap();
        }
        assert_eq!(h.range(), Some((1.0, 5.0)));
        assert_eq!(h.at(2.0).unwrap().transform(), Some(shift(2.0)));
        let mid = h.at(4.0).unwrap().transform().unwrap().matrix().translation_part();
        assert!((mid.x - 4.0).abs() < 1e-15);
        assert_eq!(h.at(0.5).err(), Some(TimeError::OutOfRange { earliest: 1.0, latest: 5.0 }));
        assert_eq!(h.at(5.5).err(), Some(TimeError::OutOfRange { earliest: 1.0, latest: 5.0 }));
        h.insert(3.0, shift(30.0)).unwrap();
        assert_eq!(h.at(3.0).unwrap().transform(), Some(shift(30.0)));
        assert_eq!(h.len(), 4);
    }

    #[test]
    fn the_search_finds_the_first_stamp_at_or_after() {
        // Uneven spacing, so that the guess is often wrong, both ways.
        let mut h = History::new(1e9);
        let times: Vec<f64> = (0..300)
            .map(|i| f64::from(i) * f64::from(i) * 0.01 + if i > 150 { 1000.0 } else { 0.0 })
            .collect();
        for &t in &times {
            h.insert(t, shift(t)).unwrap();
        }
        for k in 0..5000 {
            let t = -10.0 + f64::from(k) * 0.7;
            let want = times.partition_point(|&x| x < t);
            assert_eq!(h.search(t), want, "{t}");
        }
        for (i, &t) in times.iter().enumerate() {
            assert_eq!(h.search(t), i);
        }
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
        assert_eq!(h.at(0.5).err(), Some(TimeError::NotRigid));
        assert!(h.at(0.0).is_ok() && h.at(1.0).is_ok());
    }
}
