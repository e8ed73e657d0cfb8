//! Two-lane `f64` vectors for the localisers' sweeps over the array: SSE2 on x86_64
//! (part of its baseline, so always present), plain pairs elsewhere.
//!
//! Every sweep walks the map row by row and accumulates per column, so the same
//! operation runs on the 8 columns at once — 4 of these per row. The compiler does not
//! find that on its own for fully unrolled 8×8 loops (it pairs lanes across columns and
//! spills), and the localisers need about twice the instructions without it.

#[cfg(target_arch = "x86_64")]
mod sse2 {
    use std::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_and_pd, _mm_cmpge_pd, _mm_loadu_pd, _mm_max_pd, _mm_mul_pd,
        _mm_set1_pd, _mm_storeu_pd,
    };

    /// Two lanes.
    #[derive(Clone, Copy)]
    pub(in super::super) struct F2(__m128d);

    // SAFETY (every block below): the intrinsics are SSE2, which every x86_64 CPU has
    // and the x86_64 targets always enable; the loads and stores go through references
    // to exactly two `f64`s.
    impl F2 {
        #[inline(always)]
        pub fn load(pair: &[f64; 2]) -> F2 {
            F2(unsafe { _mm_loadu_pd(pair.as_ptr()) })
        }
        #[inline(always)]
        pub fn splat(x: f64) -> F2 {
            F2(unsafe { _mm_set1_pd(x) })
        }
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            let mut out = [0.0; 2];
            unsafe { _mm_storeu_pd(out.as_mut_ptr(), self.0) };
            out
        }
        #[inline(always)]
        pub fn add(self, b: F2) -> F2 {
            F2(unsafe { _mm_add_pd(self.0, b.0) })
        }
        #[inline(always)]
        pub fn mul(self, b: F2) -> F2 {
            F2(unsafe { _mm_mul_pd(self.0, b.0) })
        }
        /// Lane-wise larger value (the second operand where either is NaN, as `maxpd`).
        #[inline(always)]
        pub fn max(self, b: F2) -> F2 {
            F2(unsafe { _mm_max_pd(self.0, b.0) })
        }
        /// Each lane if it is at least `cut`'s, else 0.
        #[inline(always)]
        pub fn keep_at_least(self, cut: F2) -> F2 {
            F2(unsafe { _mm_and_pd(_mm_cmpge_pd(self.0, cut.0), self.0) })
        }
    }
}

/// The same operations on plain pairs (compiled for tests everywhere, so that they are
/// checked against SSE2 on x86_64).
#[cfg(any(test, not(target_arch = "x86_64")))]
mod portable {
    /// Two lanes.
    #[derive(Clone, Copy)]
    pub(in super::super) struct F2([f64; 2]);

    impl F2 {
        #[inline(always)]
        pub fn load(pair: &[f64; 2]) -> F2 {
            F2(*pair)
        }
        #[inline(always)]
        pub fn splat(x: f64) -> F2 {
            F2([x, x])
        }
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            self.0
        }
        #[inline(always)]
        pub fn add(self, b: F2) -> F2 {
            F2([self.0[0] + b.0[0], self.0[1] + b.0[1]])
        }
        #[inline(always)]
        pub fn mul(self, b: F2) -> F2 {
            F2([self.0[0] * b.0[0], self.0[1] * b.0[1]])
        }
        #[inline(always)]
        pub fn max(self, b: F2) -> F2 {
            let m = |a: f64, b: f64| if a > b { a } else { b };
            F2([m(self.0[0], b.0[0]), m(self.0[1], b.0[1])])
        }
        #[inline(always)]
        pub fn keep_at_least(self, cut: F2) -> F2 {
            let k = |v: f64, c: f64| if v >= c { v } else { 0.0 };
            F2([k(self.0[0], cut.0[0]), k(self.0[1], cut.0[1])])
        }
    }
}

#[cfg(not(target_arch = "x86_64"))]
pub(super) use portable::F2;
#[cfg(target_arch = "x86_64")]
pub(super) use sse2::F2;

impl F2 {
    /// Both lanes' sum.
    #[inline(always)]
    pub fn sum(self) -> f64 {
        let [a, b] = self.to_array();
        a + b
    }
}

/// Lanes per row of the map.
pub(super) const PAIRS: usize = deft_framework::TACTILE_COLS / 2;

/// A row of the map as `PAIRS` two-lane vectors.
#[inline(always)]
pub(super) fn load_row(row: &[f64; deft_framework::TACTILE_COLS]) -> [F2; PAIRS] {
    std::array::from_fn(|c| F2::load(row[2 * c..2 * c + 2].try_into().expect("two lanes")))
}

/// The lanes as one array of columns.
#[inline(always)]
pub(super) fn unpack(v: &[F2; PAIRS]) -> [f64; deft_framework::TACTILE_COLS] {
    std::array::from_fn(|j| v[j / 2].to_array()[j % 2])
}

/// Σ over every lane, as a tree of lane-wise adds.
#[inline(always)]
pub(super) fn total(v: &[F2; PAIRS]) -> f64 {
    let mut b = *v;
    let mut n = PAIRS;
    while n > 1 {
        let half = n / 2;
        for k in 0..half {
            b[k] = b[k].add(b[k + n - half]);
        }
        n -= half;
    }
    b[0].sum()
}

/// Largest lane, as a tree of lane-wise maxima.
#[inline(always)]
pub(super) fn largest(v: &[F2; PAIRS]) -> f64 {
    let mut b = *v;
    let mut n = PAIRS;
    while n > 1 {
        let half = n / 2;
        for k in 0..half {
            b[k] = b[k].max(b[k + n - half]);
        }
        n -= half;
    }
    let [x, y] = b[0].to_array();
    if y > x { y } else { x }
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::{portable, sse2};

    #[test]
    fn sse2_and_portable_lanes_agree_to_the_bit() {
        let values = [
            0.0, -0.0, 1.5, -2.25, 1e300, -1e-300, 3.0, 3.0, 7.125, -7.125, 0.1, 0.2,
        ];
        for a in values.chunks_exact(2) {
            for b in values.chunks_exact(2) {
                let (a, b): (&[f64; 2], &[f64; 2]) = (a.try_into().unwrap(), b.try_into().unwrap());
                let (s, t) = (sse2::F2::load(a), sse2::F2::load(b));
                let (p, q) = (portable::F2::load(a), portable::F2::load(b));
                let bits = |x: [f64; 2]| x.map(f64::to_bits);
                assert_eq!(bits(s.add(t).to_array()), bits(p.add(q).to_array()));
                assert_eq!(bits(s.mul(t).to_array()), bits(p.mul(q).to_array()));
                assert_eq!(bits(s.max(t).to_array()), bits(p.max(q).to_array()));
                assert_eq!(
                    bits(s.keep_at_least(t).to_array()),
                    bits(p.keep_at_least(q).to_array())
                );
                assert_eq!(
                    bits(sse2::F2::splat(a[0]).to_array()),
                    bits(portable::F2::splat(a[0]).to_array())
                );
            }
        }
    }
}
