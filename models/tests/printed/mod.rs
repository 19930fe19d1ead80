//! The thesis's printed tables that both the anthropometry tests and the example that
//! prints `docs/validation.md`'s tables read: one typing of each printed number.

/// Table 3.3: S_i, printed S_v, S_h (kN/m).
pub const TABLE_3_3: [(usize, f64, f64); 15] = [
    (1, 645.93, 1045.29),
    (2, 747.22, 480.72),
    (3, 1073.14, 2585.66),
    (4, 107.98, 1744.02),
    (5, 107.98, 1744.02),
    (6, 75.61, 2174.44),
    (7, 75.61, 2174.44),
    (8, 793.07, 2642.92),
    (9, 2140.37, 1599.42),
    (10, 3119.12, 182.30),
    (11, 3119.12, 182.30),
    (12, 125.73, 2560.14),
    (13, 125.73, 2560.14),
    (14, 2136.22, 129.24),
    (15, 2136.22, 129.24),
];
