//! The truth tables of `tests/data/`: `area_truth.csv` (exact F of f32-exact
//! inputs) and `sample_truth.csv` (exact images of (s, t) under both maps,
//! with the derivatives of the exact inverse), both by mpmath at 40 digits.

/// `tests/data/area_truth.csv`, as committed.
pub const AREA_CSV: &str = include_str!("../../tests/data/area_truth.csv");
/// `tests/data/sample_truth.csv`, as committed.
pub const SAMPLE_CSV: &str = include_str!("../../tests/data/sample_truth.csv");

/// One row of `area_truth.csv`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaRow {
    pub alpha: f64,
    pub beta: f64,
    pub area: f64,
}

/// Every row of `area_truth.csv`.
pub fn area_table() -> Vec<AreaRow> {
    AREA_CSV
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            AreaRow {
                alpha: v[0],
                beta: v[1],
                area: v[2],
            }
        })
        .collect()
}

/// The table's F for inputs equal (as f64) to the given ones.
pub fn exact_area_for(rows: &[AreaRow], alpha: f64, beta: f64) -> Option<f64> {
    rows.iter()
        .find(|r| r.alpha == alpha && r.beta == beta)
        .map(|r| r.area)
}

/// One row of `sample_truth.csv`: the exact image of (s, t), the index of
/// its largest component, and the derivatives of the exact inverse map with
/// respect to the two other components (a, b in index order).
#[derive(Clone, Debug, PartialEq)]
pub struct SampleRow {
    pub map: String,
    pub alpha: f64,
    pub beta: f64,
    pub s: f64,
    pub t: f64,
    pub dir: [f64; 3],
    pub big: usize,
    pub ds_da: f64,
    pub ds_db: f64,
    pub dt_da: f64,
    pub dt_db: f64,
}

impl SampleRow {
    /// First-order errors (|Δs|, |Δt|) of a returned direction, judged by
    /// its two smaller components through the exact inverse's derivatives
    /// (the largest is determined by them on the sphere).
    pub fn st_error(&self, d: [f64; 3]) -> (f64, f64) {
        let others: Vec<usize> = (0..3).filter(|&i| i != self.big).collect();
        let da = d[others[0]] - self.dir[others[0]];
        let db = d[others[1]] - self.dir[others[1]];
        (
            (self.ds_da * da + self.ds_db * db).abs(),
            (self.dt_da * da + self.dt_db * db).abs(),
        )
    }
}

/// Every row of `sample_truth.csv`.
pub fn sample_table() -> Vec<SampleRow> {
    SAMPLE_CSV
        .lines()
        .skip(1)
        .map(|l| {
            let mut it = l.split(',');
            let map = it.next().unwrap().to_string();
            let v: Vec<f64> = it.map(|x| x.parse().unwrap()).collect();
            SampleRow {
                map,
                alpha: v[0],
                beta: v[1],
                s: v[2],
                t: v[3],
                dir: [v[4], v[5], v[6]],
                big: v[7] as usize,
                ds_da: v[8],
                ds_db: v[9],
                dt_da: v[10],
                dt_db: v[11],
            }
        })
        .collect()
}
