//! Java 3D's 17 screen-door patterns (TransparencyAttributes.SCREEN_DOOR).
//!
//! Pattern k keeps k of every 16 pixels (k = ⌊(1 − transparency)·16⌋). Each is a 4×4 cell
//! repeated over the window: row r is the window row `y mod 4` counted from the **bottom**
//! (OpenGL window coordinates), column c is `x mod 4`. The bits are Java 3D's
//! (JAVA3D-REFERENCE.md §4.4); the oracle measured levels 3, 4, 8 and 12 pixel for pixel.

/// `PATTERNS[k][row]`: bit c (from the most significant of 4) set = column c drawn.
const PATTERNS: [[u8; 4]; 17] = [
    [0b0000, 0b0000, 0b0000, 0b0000],
    [0b0000, 0b0010, 0b0000, 0b0000],
    [0b0000, 0b0010, 0b0000, 0b1000],
    [0b0000, 0b1010, 0b0000, 0b1000],
    [0b0000, 0b1010, 0b0000, 0b1010],
    [0b0001, 0b1010, 0b0000, 0b1010],
    [0b0001, 0b1010, 0b0100, 0b1010],
    [0b0101, 0b1010, 0b0100, 0b1010],
    [0b0101, 0b1010, 0b0101, 0b1010],
    [0b0111, 0b1010, 0b0101, 0b1010],
    [0b0111, 0b1010, 0b1101, 0b1010],
    [0b1111, 0b1010, 0b1101, 0b1010],
    [0b1111, 0b1010, 0b1111, 0b1010],
    [0b1111, 0b1011, 0b1111, 0b1010],
    [0b1111, 0b1011, 0b1111, 0b1110],
    [0b1111, 0b1111, 0b1111, 0b1110],
    [0b1111, 0b1111, 0b1111, 0b1111],
];

/// True when pattern `level` draws window pixel (x, y_gl), y_gl counted from the bottom.
#[inline]
pub fn keeps(level: u8, x: i64, y_gl: i64) -> bool {
    let row = PATTERNS[level.min(16) as usize][y_gl.rem_euclid(4) as usize];
    let col = x.rem_euclid(4) as u32;
    row & (0b1000 >> col) != 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_k_keeps_k_of_16() {
        for k in 0..=16u8 {
            let n = (0..4)
                .flat_map(|y| (0..4).map(move |x| (x, y)))
                .filter(|&(x, y)| keeps(k, x, y))
                .count();
            assert_eq!(n, k as usize, "pattern {k}");
        }
    }

    #[test]
    fn level_3_is_the_measured_transparency_example_cell() {
        let kept: Vec<(i64, i64)> = (0..4)
            .flat_map(|y| (0..4).map(move |x| (x, y)))
            .filter(|&(x, y)| keeps(3, x, y))
            .collect();
        assert_eq!(kept, vec![(0, 1), (2, 1), (0, 3)]);
    }

    #[test]
    fn level_8_is_a_checkerboard() {
        for y in 0..8 {
            for x in 0..8 {
                assert_eq!(keeps(8, x, y), (x + y) % 2 == 1);
            }
        }
    }
}
