//! Euler sequences as constants: [`with_fixed_axes!`] runs a batch loop with the sequence's
//! axes and kind as const generics, so that the formulas' component indices and branches fold
//! away in the compiled loop (with the axes known only at run time, the four-lane loop read
//! each component through its index from the stack and stored the angles by masked moves).

use crate::qmath::Sequence;

/// A sequence known at run time ([`Sequence`]) or as constants ([`Fixed`]).
pub trait Axes: Copy + Sync {
    fn sequence(self) -> Sequence;
}

impl Axes for Sequence {
    #[inline(always)]
    fn sequence(self) -> Sequence {
        self
    }
}

/// The three-axis sequence `I`, `J`, `L`, intrinsic or not, as constants.
#[derive(Clone, Copy)]
pub struct Fixed<const I: usize, const J: usize, const L: usize, const INTRINSIC: bool>;

impl<const I: usize, const J: usize, const L: usize, const INTRINSIC: bool> Axes
    for Fixed<I, J, L, INTRINSIC>
{
    #[inline(always)]
    fn sequence(self) -> Sequence {
        Sequence { axes: [I, J, L], len: 3, intrinsic: INTRINSIC }
    }
}

/// `$body` with `$s` bound to the sequence `$seq` as a [`Fixed`] where it is one of the 24
/// of three axes, else to `$seq` itself: `$body` is compiled once for each.
macro_rules! with_fixed_axes {
    ($seq:expr, $s:ident => $body:expr) => {{
        use $crate::axes::Fixed;
        let seq: $crate::qmath::Sequence = $seq;
        match (seq.len, seq.axes, seq.intrinsic) {
            (3, [0, 1, 2], true) => {
                let $s = Fixed::<0, 1, 2, true>;
                $body
            }
            (3, [0, 2, 1], true) => {
                let $s = Fixed::<0, 2, 1, true>;
                $body
            }
            (3, [1, 0, 2], true) => {
                let $s = Fixed::<1, 0, 2, true>;
                $body
            }
            (3, [1, 2, 0], true) => {
                let $s = Fixed::<1, 2, 0, true>;
                $body
            }
            (3, [2, 0, 1], true) => {
                let $s = Fixed::<2, 0, 1, true>;
                $body
            }
            (3, [2, 1, 0], true) => {
                let $s = Fixed::<2, 1, 0, true>;
                $body
            }
            (3, [0, 1, 0], true) => {
                let $s = Fixed::<0, 1, 0, true>;
                $body
            }
            (3, [0, 2, 0], true) => {
                let $s = Fixed::<0, 2, 0, true>;
                $body
            }
            (3, [1, 0, 1], true) => {
                let $s = Fixed::<1, 0, 1, true>;
                $body
            }
            (3, [1, 2, 1], true) => {
                let $s = Fixed::<1, 2, 1, true>;
                $body
            }
            (3, [2, 0, 2], true) => {
                let $s = Fixed::<2, 0, 2, true>;
                $body
            }
            (3, [2, 1, 2], true) => {
                let $s = Fixed::<2, 1, 2, true>;
                $body
            }
            (3, [0, 1, 2], false) => {
                let $s = Fixed::<0, 1, 2, false>;
                $body
            }
            (3, [0, 2, 1], false) => {
                let $s = Fixed::<0, 2, 1, false>;
                $body
            }
            (3, [1, 0, 2], false) => {
                let $s = Fixed::<1, 0, 2, false>;
                $body
            }
            (3, [1, 2, 0], false) => {
                let $s = Fixed::<1, 2, 0, false>;
                $body
            }
            (3, [2, 0, 1], false) => {
                let $s = Fixed::<2, 0, 1, false>;
                $body
            }
            (3, [2, 1, 0], false) => {
                let $s = Fixed::<2, 1, 0, false>;
                $body
            }
            (3, [0, 1, 0], false) => {
                let $s = Fixed::<0, 1, 0, false>;
                $body
            }
            (3, [0, 2, 0], false) => {
                let $s = Fixed::<0, 2, 0, false>;
                $body
            }
            (3, [1, 0, 1], false) => {
                let $s = Fixed::<1, 0, 1, false>;
                $body
            }
            (3, [1, 2, 1], false) => {
                let $s = Fixed::<1, 2, 1, false>;
                $body
            }
            (3, [2, 0, 2], false) => {
                let $s = Fixed::<2, 0, 2, false>;
                $body
            }
            (3, [2, 1, 2], false) => {
                let $s = Fixed::<2, 1, 2, false>;
                $body
            }
            _ => {
                let $s = seq;
                $body
            }
        }
    }};
}
pub(crate) use with_fixed_axes;
