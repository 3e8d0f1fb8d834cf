//! The square-mod-61 lattice hash and the tables baked from it at compile time.

/// The period of the noise along every axis, and the modulus of the hash.
pub const PERIOD: u32 = 61;

/// `P(v) = v*v mod 61`, the hash of docs/SPEC.md section 1, for any `v` (the crate only needs
/// `v <= 121`, where `v*v` fits in 16 bits).
#[inline]
#[must_use]
pub const fn perm(v: u32) -> u32 {
    (v % PERIOD) * (v % PERIOD) % PERIOD
}

/// The 2D corner hash `H2(x, y) = P(x + P(y))` for lattice indices `x, y` in `0..=61`.
#[inline]
#[must_use]
pub const fn hash2(x: u32, y: u32) -> u32 {
    perm(x + perm(y))
}

/// `lowbias32`, the seed mix of docs/SPEC.md section 6: a bijection of `u32` with `mix32(0) = 0`.
#[inline]
#[must_use]
pub(crate) const fn mix32(mut s: u32) -> u32 {
    s ^= s >> 16;
    s = s.wrapping_mul(0x7feb_352d);
    s ^= s >> 15;
    s = s.wrapping_mul(0x846c_a68b);
    s ^ (s >> 16)
}

/// The lattice offsets of seed `seed` on the axes x, y, z, w: digit `k` of `mix32(seed)`
/// in base 61, each in `0..61`. Seed 0 gives no offset.
#[inline]
#[must_use]
pub(crate) const fn offsets(seed: u32) -> [u32; 4] {
    let m = mix32(seed);
    [
        m % PERIOD,
        (m / PERIOD) % PERIOD,
        (m / (PERIOD * PERIOD)) % PERIOD,
        (m / (PERIOD * PERIOD * PERIOD)) % PERIOD,
    ]
}

/// Number of entries of [`CELLS`]: one per 2D lattice cell of one period.
pub(crate) const CELL_COUNT: usize = (PERIOD * PERIOD) as usize;

/// Per-cell packed gradient bits, indexed by `x * 61 + y` for `x, y` in `0..61`.
///
/// Bits `4c..4c+4` of the entry of cell `(x, y)` hold the low four bits of the hash of the
/// cell's corner `c`, where bit 0 of `c` is the x offset and bit 1 the y offset:
/// `H2(x + (c & 1), y + (c >> 1))`. Those four bits are the gradient signs of that corner
/// on the x, y, z and w axes.
///
/// One entry of padding (zero) follows the last cell, so that a 32-bit hardware gather of
/// any cell's entry stays inside the array.
pub(crate) static CELLS: [u16; CELL_COUNT + 1] = build_cells();

/// `P(v) | P(v + 1) << 8` for `v` in `0..61`: the two hashes a 3D or 4D corner chain needs
/// from one axis (this is row 0 of the 2D hash table, since `H2(v, 0) = P(v)`).
/// One entry of padding follows, as for [`CELLS`].
pub(crate) static ROW: [u16; PERIOD as usize + 1] = build_row();

const fn build_cells() -> [u16; CELL_COUNT + 1] {
    let mut t = [0u16; CELL_COUNT + 1];
    let mut x = 0;
    while x < PERIOD {
        let mut y = 0;
        while y < PERIOD {
            let mut packed = 0u32;
            let mut c = 0;
            while c < 4 {
                packed |= (hash2(x + (c & 1), y + (c >> 1)) & 0xF) << (4 * c);
                c += 1;
            }
            t[(x * PERIOD + y) as usize] = packed as u16;
            y += 1;
        }
        x += 1;
    }
    t
}

const fn build_row() -> [u16; PERIOD as usize + 1] {
    let mut t = [0u16; PERIOD as usize + 1];
    let mut v = 0;
    while v < PERIOD {
        t[v as usize] = (perm(v) | perm(v + 1) << 8) as u16;
        v += 1;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perm_every_input_to_121() {
        for v in 0..=121u32 {
            assert_eq!(perm(v), (v * v) % 61, "P({v})");
        }
        assert_eq!(perm(0), 0);
        for k in 0..=60 {
            assert_eq!(perm(61 + k), perm(k));
            // Mirror symmetry: P(61 - v) = P(v).
            assert_eq!(perm(61 - k), perm(k));
        }
    }

    #[test]
    fn perm_has_31_values() {
        let mut seen = [false; 61];
        for v in 0..61 {
            seen[perm(v) as usize] = true;
        }
        assert_eq!(seen.iter().filter(|&&s| s).count(), 31);
    }

    #[test]
    fn every_cell_entry_matches_the_hash() {
        for x in 0..61u32 {
            for y in 0..61u32 {
                let e = u32::from(CELLS[(x * 61 + y) as usize]);
                for c in 0..4u32 {
                    let h = ((x + (c & 1)) + ((y + (c >> 1)) * (y + (c >> 1)) % 61)) % 61;
                    let h = (h * h) % 61;
                    assert_eq!((e >> (4 * c)) & 0xF, h & 0xF, "cell ({x}, {y}) corner {c}");
                }
            }
        }
    }

    /// lowbias32 on known values (the constants of Chris Wellons' hash prospector), and
    /// the offsets as base-61 digits.
    #[test]
    fn seed_mix_and_offsets() {
        assert_eq!(mix32(0), 0);
        assert_eq!(offsets(0), [0; 4]);
        for s in [1u32, 2, 60, 61, 0xdead_beef, u32::MAX] {
            let mut m = s;
            m ^= m >> 16;
            m = m.wrapping_mul(0x7feb_352d);
            m ^= m >> 15;
            m = m.wrapping_mul(0x846c_a68b);
            m ^= m >> 16;
            assert_eq!(mix32(s), m);
            let o = offsets(s);
            let back = u64::from(o[0])
                + 61 * (u64::from(o[1]) + 61 * (u64::from(o[2]) + 61 * u64::from(o[3])));
            assert_eq!(back, u64::from(m) % (61u64 * 61 * 61 * 61), "seed {s}");
            assert!(o.iter().all(|&d| d < 61));
        }
    }

    #[test]
    fn every_row_entry_matches_the_hash() {
        for v in 0..61u32 {
            let e = u32::from(ROW[v as usize]);
            assert_eq!(e & 0xFF, (v * v) % 61);
            assert_eq!(e >> 8, ((v + 1) * (v + 1)) % 61);
        }
    }
}
