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
    ($seq:expr, $s:ident => $body:expr) => {
        $crate::axes::with_fixed_axes!(@arms $seq, $s, $body;
            [0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0],
            [0, 1, 0], [0, 2, 0], [1, 0, 1], [1, 2, 1], [2, 0, 2], [2, 1, 2])
    };
    (@arms $seq:expr, $s:ident, $body:expr; $([$i:literal, $j:literal, $l:literal]),*) => {{
        use $crate::axes::Fixed;
        let seq: $crate::qmath::Sequence = $seq;
        match (seq.len, seq.axes, seq.intrinsic) {
            $(
                (3, [$i, $j, $l], true) => {
                    let $s = Fixed::<$i, $j, $l, true>;
                    $body
                }
                (3, [$i, $j, $l], false) => {
                    let $s = Fixed::<$i, $j, $l, false>;
                    $body
                }
            )*
            _ => {
                let $s = seq;
                $body
            }
        }
    }};
}
pub(crate) use with_fixed_axes;

#[cfg(test)]
mod tests {
    use crate::qmath::Sequence;

    /// Every three-axis sequence reaches its constants, not the run-time fallback.
    #[test]
    fn every_sequence_of_three_axes_is_fixed() {
        for seq in ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"] {
            for seq in [seq.to_string(), seq.to_uppercase()] {
                let s = Sequence::parse(&seq, true).unwrap();
                let name = with_fixed_axes!(s, k => std::any::type_name_of_val(&k));
                assert!(name.contains("Fixed"), "{seq}: {name}");
                let back = with_fixed_axes!(s, k => crate::axes::Axes::sequence(k));
                assert_eq!((back.axes, back.intrinsic), (s.axes, s.intrinsic), "{seq}");
            }
        }
        let two = Sequence::parse("xy", false).unwrap();
        assert!(!with_fixed_axes!(two, k => std::any::type_name_of_val(&k)).contains("Fixed"));
    }
}
