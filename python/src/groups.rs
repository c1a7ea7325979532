//! `Rotation.create_group`: the finite groups of rotations in 3-D (scipy's): the cyclic
//! groups Cn, the dihedral groups Dn, and the rotations of the tetrahedron (T, 12), the
//! octahedron (O, 24) and the icosahedron (I, 60); and `Rotation.reduce`, the smallest
//! rotation `l p r` with `l` and `r` from such groups.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::qmath::{self, Q};

/// `axis` (`"x"` … `"Z"`) as an index.
fn axis_index(axis: &str) -> PyResult<usize> {
    match axis {
        "x" | "X" => Ok(0),
        "y" | "Y" => Ok(1),
        "z" | "Z" => Ok(2),
        _ => Err(PyValueError::new_err("`axis` must be one of x, y, z, X, Y, Z")),
    }
}

/// The `n` turns by `2πk/n` about the basis axis `axis`.
fn cyclic(n: usize, axis: usize) -> Vec<Q> {
    let step = 2.0 * std::f64::consts::PI / n as f64;
    (0..n)
        .map(|k| {
            let mut v = [0.0; 3];
            v[axis] = k as f64 * step;
            qmath::from_rotvec(v)
        })
        .collect()
}

/// Cn and the `n` half turns about axes at angles `πk/n` in the plane across `axis`.
fn dihedral(n: usize, axis: usize) -> Vec<Q> {
    let mut out = cyclic(n, axis);
    let step = std::f64::consts::PI / n as f64;
    for k in 0..n {
        let (s, c) = (k as f64 * step).sin_cos();
        // (0, cos, sin) in the axes after `axis`, cyclically.
        let mut v = [0.0; 3];
        v[(axis + 1) % 3] = c * std::f64::consts::PI;
        v[(axis + 2) % 3] = s * std::f64::consts::PI;
        out.push(qmath::from_rotvec(v));
    }
    out
}

/// Every quaternion with `values` in some of the four places, all signs of its non-zero
/// entries, and one of each pair `±q` (the first non-zero entry positive): `even` takes the
/// even permutations of `values` only.
fn signed_permutations(values: [f64; 4], even: bool) -> Vec<Q> {
    let mut out: Vec<Q> = Vec::new();
    for p in 0..24usize {
        // The p-th permutation of 0..4 (Lehmer code), and its parity.
        let (mut rest, mut perm, mut code) = (vec![0, 1, 2, 3], [0usize; 4], p);
        let mut inversions = 0;
        for (i, slot) in perm.iter_mut().enumerate() {
            let f = [6, 2, 1, 1][i];
            let j = code / f;
            code %= f;
            inversions += j;
            *slot = rest.remove(j);
        }
        if even && inversions % 2 == 1 {
            continue;
        }
        for signs in 0..16u32 {
            let mut q = [0.0; 4];
            for (i, &at) in perm.iter().enumerate() {
                // No sign for a zero (no −0 in the output).
                q[at] = if signs >> i & 1 == 1 && values[i] != 0.0 { -values[i] } else { values[i] };
            }
            let first = q.iter().copied().find(|&x| x != 0.0).unwrap_or(1.0);
            if first > 0.0 && !out.contains(&q) {
                out.push(q);
            }
        }
    }
    out
}

/// The 12 rotations of the tetrahedron: the identity, the half turns about the axes, and
/// the thirds of a turn about the cube's diagonals.
fn tetrahedral() -> Vec<Q> {
    let mut out = signed_permutations([1.0, 0.0, 0.0, 0.0], false);
    out.extend(signed_permutations([0.5; 4], false));
    out
}

/// The group of `name` (`"I"`, `"O"`, `"T"`, `"Cn"`, `"Dn"`), `Cn` and `Dn` about `axis`.
pub fn create_group(name: &str, axis: &str) -> PyResult<Vec<Q>> {
    let axis = axis_index(axis)?;
    let order = |digits: &str| -> PyResult<usize> {
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(PyValueError::new_err("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'"));
        }
        match digits.parse::<usize>() {
            Ok(0) => Err(PyValueError::new_err("Group order must be positive")),
            Ok(n) if n <= 1 << 24 => Ok(n),
            _ => Err(PyValueError::new_err("Group order is too large (at most 2**24)")),
        }
    };
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    Ok(match name {
        "T" => tetrahedral(),
        "O" => {
            let mut out = tetrahedral();
            out.extend(signed_permutations([half, half, 0.0, 0.0], false));
            out
        }
        "I" => {
            let mut out = tetrahedral();
            out.extend(signed_permutations([0.5, 0.5 / phi, phi / 2.0, 0.0], true));
            out
        }
        _ if name.starts_with('C') => cyclic(order(&name[1..])?, axis),
        _ if name.starts_with('D') => dihedral(order(&name[1..])?, axis),
        _ => return Err(PyValueError::new_err("`group` must be one of 'I', 'O', 'T', 'Dn', 'Cn'")),
    })
}

/// For each rotation `p`, the `l p r` of least angle with `l` from `left` and `r` from
/// `right` (the largest `|w|`; the first such pair, `l` before `r`, as scipy's search), and
/// the indices of `l` and `r`.
pub fn reduce(p: &[Q], left: &[Q], right: &[Q]) -> (Vec<Q>, Vec<usize>, Vec<usize>) {
    let (mut out, mut li, mut ri) = (Vec::with_capacity(p.len()), Vec::new(), Vec::new());
    for &q in p {
        let mut best = (f64::NEG_INFINITY, 0, 0, q);
        for (i, &l) in left.iter().enumerate() {
            let lq = qmath::compose(l, q);
            for (j, &r) in right.iter().enumerate() {
                let m = qmath::compose_unit(lq, r);
                if m[3].abs() > best.0 {
                    best = (m[3].abs(), i, j, m);
                }
            }
        }
        out.push(best.3);
        li.push(best.1);
        ri.push(best.2);
    }
    (out, li, ri)
}
