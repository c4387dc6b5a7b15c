//! The poses file of `kanegen ik`: a CSV with a header whose columns are
//! read by name, in any order: `t` (s), `x,y,z` (m) and the orientation,
//! either a unit quaternion `qx,qy,qz,qw` (`[x, y, z, w]` order) or the
//! rotation matrix by rows `r11,r12,…,r33`. Each row is the tip frame in
//! the base frame, as `forward_kinematics` returns it. Other columns are
//! ignored and may hold any text; blank lines and `#` lines are skipped.
//!
//! Refused, naming the file and line: an empty file, a missing column, a
//! row with another number of fields than the header, a field that is not
//! a finite number, a time that does not increase strictly, a quaternion
//! whose norm is off 1 by more than [`UNIT_TOLERANCE`], a matrix whose
//! `RᵀR` is off the identity by more than [`UNIT_TOLERANCE`] in some entry
//! or whose determinant is negative (a reflection). A quaternion within the
//! tolerance is divided by its norm (a change of at most 1e-6 relative); a
//! matrix within it is used as given.

use crate::csv::{self, CsvError, Table};
use crate::number::sig4;
use std::path::{Path, PathBuf};

/// The tolerance on `|‖q‖ − 1|` of a quaternion and on each entry of
/// `RᵀR − I` of a rotation matrix (dimensionless).
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// The quaternion's columns, in the order `[x, y, z, w]`.
pub const QUATERNION: [&str; 4] = ["qx", "qy", "qz", "qw"];

/// The rotation matrix's columns, row by row.
pub const MATRIX: [&str; 9] = ["r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33"];

/// Why a poses file cannot be used; each variant names the file and line.
#[derive(Debug, thiserror::Error)]
pub enum PosesError {
    /// No header.
    #[error("{path}:1: the file is empty (expected a header such as `t,x,y,z,qx,qy,qz,qw`)")]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// No column of the header is a pose column.
    #[error("{path}:{line}: not a poses file: no header with t,x,y,z,qx,qy,qz,qw (the first line that is neither blank nor a `#` comment reads `{header}`)")]
    NoHeader {
        /// The file.
        path: PathBuf,
        /// The line taken for the header.
        line: usize,
        /// Its text.
        header: String,
    },
    /// A required column is missing.
    #[error("{path}:{line}: missing column `{column}` in the header (a pose is t,x,y,z with qx,qy,qz,qw or r11..r33)")]
    MissingColumn {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
        /// The column.
        column: String,
    },
    /// Both orientation forms are present.
    #[error(
        "{path}:{line}: the header has both a quaternion (qx,qy,qz,qw) and a rotation matrix (r11..r33): give one"
    )]
    BothOrientations {
        /// The file.
        path: PathBuf,
        /// The header's line.
        line: usize,
    },
    /// A quaternion is not of unit norm.
    #[error("{path}:{line}: the quaternion (qx, qy, qz, qw) = ({q}) has norm {norm}, not 1 (|norm - 1| = {off:.1e} > {UNIT_TOLERANCE:e}): give a unit quaternion")]
    NotUnit {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// The quaternion as written (four significant figures).
        q: String,
        /// Its norm.
        norm: String,
        /// `|‖q‖ − 1|`.
        off: f64,
    },
    /// A rotation matrix is not orthonormal, or is a reflection.
    #[error("{path}:{line}: the rotation r11..r33 is not a rotation matrix: {why}")]
    NotRotation {
        /// The file.
        path: PathBuf,
        /// The line.
        line: usize,
        /// What is wrong.
        why: String,
    },
    /// The CSV itself is malformed (fields, numbers, time).
    #[error(transparent)]
    Csv(#[from] CsvError),
}

/// The poses of a file, with the line of each.
#[derive(Clone, Debug)]
pub struct Poses {
    /// The file.
    pub path: PathBuf,
    /// Sample times (s), strictly increasing.
    pub t: Vec<f64>,
    /// The tip pose of each sample: row-major homogeneous 4×4 (m).
    pub pose: Vec<[[f64; 4]; 4]>,
    /// The 1-based file line of each sample.
    pub lines: Vec<usize>,
}

/// Where the orientation is: the columns of `qx,qy,qz,qw` or of `r11..r33`.
enum Orientation {
    Quaternion(Vec<usize>),
    Matrix(Vec<usize>),
}

fn is_pose_column(name: &str) -> bool {
    ["t", "x", "y", "z"].contains(&name) || QUATERNION.contains(&name) || MATRIX.contains(&name)
}

/// Reads and checks a poses file (see [the module docs](self)).
pub fn read(path: &Path) -> Result<Poses, PosesError> {
    let table = csv::read_selected(path, is_pose_column).map_err(|e| match e {
        CsvError::Empty { path } => PosesError::Empty { path },
        CsvError::NoHeader { path, line, header } => PosesError::NoHeader { path, line, header },
        e => PosesError::Csv(e),
    })?;
    from_table(&table)
}

/// Checks a table read from a poses file.
pub fn from_table(table: &Table) -> Result<Poses, PosesError> {
    let (path, header_line) = (table.path.clone(), table.header_line);
    let require = |name: &str| {
        table.column(name).ok_or_else(|| PosesError::MissingColumn {
            path: path.clone(),
            line: header_line,
            column: name.into(),
        })
    };
    let it = require("t")?;
    let ip = [require("x")?, require("y")?, require("z")?];
    let group = |names: &[&str]| table.group(&names.iter().map(|n| n.to_string()).collect::<Vec<_>>());
    let (quaternion, matrix) = (group(&QUATERNION)?, group(&MATRIX)?);
    let orientation = match (quaternion, matrix) {
        (Some(_), Some(_)) => return Err(PosesError::BothOrientations { path, line: header_line }),
        (None, None) => return Err(PosesError::MissingColumn { path, line: header_line, column: "qx".into() }),
        (Some(iq), None) => Orientation::Quaternion(iq),
        (None, Some(im)) => Orientation::Matrix(im),
    };
    let mut poses = Poses { path: path.clone(), t: vec![], pose: vec![], lines: table.lines.clone() };
    for (row, &line) in table.rows.iter().zip(&table.lines) {
        let r = match &orientation {
            Orientation::Quaternion(iq) => rotation_of_quaternion(&path, line, std::array::from_fn(|i| row[iq[i]]))?,
            Orientation::Matrix(im) => checked_matrix(&path, line, std::array::from_fn(|i| row[im[i]]))?,
        };
        let mut pose = [[0.0, 0.0, 0.0, 1.0]; 4];
        for i in 0..3 {
            pose[i] = [r[i][0], r[i][1], r[i][2], row[ip[i]]];
        }
        poses.t.push(row[it]);
        poses.pose.push(pose);
    }
    for k in 1..poses.t.len() {
        if poses.t[k] <= poses.t[k - 1] {
            return Err(PosesError::Csv(CsvError::TimeNotIncreasing {
                path,
                line: poses.lines[k],
                t: poses.t[k],
                previous: poses.t[k - 1],
                previous_line: poses.lines[k - 1],
            }));
        }
    }
    Ok(poses)
}

/// The rotation of a quaternion `[x, y, z, w]` whose norm is within
/// [`UNIT_TOLERANCE`] of 1, after dividing it by its norm.
fn rotation_of_quaternion(path: &Path, line: usize, q: [f64; 4]) -> Result<[[f64; 3]; 3], PosesError> {
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    let off = (norm - 1.0).abs();
    if off.is_nan() || off > UNIT_TOLERANCE {
        return Err(PosesError::NotUnit {
            path: path.to_path_buf(),
            line,
            q: q.map(sig4).join(", "),
            norm: format!("{norm:.9}"),
            off,
        });
    }
    let [x, y, z, w] = q.map(|v| v / norm);
    Ok([
        [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
        [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
        [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
    ])
}

/// The matrix `r11..r33` by rows, if `RᵀR` is the identity within
/// [`UNIT_TOLERANCE`] and its determinant is positive.
fn checked_matrix(path: &Path, line: usize, r: [f64; 9]) -> Result<[[f64; 3]; 3], PosesError> {
    let m: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| r[3 * i + j]));
    let mut defect = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            let dot = (0..3).map(|k| m[k][i] * m[k][j]).sum::<f64>();
            defect = defect.max((dot - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    let bad = |why: String| PosesError::NotRotation { path: path.to_path_buf(), line, why };
    if defect > UNIT_TOLERANCE {
        return Err(bad(format!(
            "the largest entry of RᵀR − I is {defect:.1e} > {UNIT_TOLERANCE:e} (its columns must be orthonormal)"
        )));
    }
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if det < 0.0 {
        return Err(bad(format!("its determinant is {}: a reflection, not a rotation", sig4(det))));
    }
    Ok(m)
}

/// The unit quaternion `[x, y, z, w]` (`w ≥ 0`) of a rotation matrix
/// (Shepperd's method: from the largest of `w², x², y², z²`, accurate to
/// rounding for every rotation).
pub fn quaternion_of(r: &[[f64; 4]; 4]) -> [f64; 4] {
    let (m00, m11, m22) = (r[0][0], r[1][1], r[2][2]);
    let trace = m00 + m11 + m22;
    let q = if trace >= m00.max(m11).max(m22) {
        let s = 2.0 * (1.0 + trace).sqrt();
        [(r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s, s / 4.0]
    } else if m00 >= m11 && m00 >= m22 {
        let s = 2.0 * (1.0 + m00 - m11 - m22).sqrt();
        [s / 4.0, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s, (r[2][1] - r[1][2]) / s]
    } else if m11 >= m22 {
        let s = 2.0 * (1.0 + m11 - m00 - m22).sqrt();
        [(r[0][1] + r[1][0]) / s, s / 4.0, (r[1][2] + r[2][1]) / s, (r[0][2] - r[2][0]) / s]
    } else {
        let s = 2.0 * (1.0 + m22 - m00 - m11).sqrt();
        [(r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, s / 4.0, (r[1][0] - r[0][1]) / s]
    };
    if q[3] < 0.0 {
        q.map(|v| -v)
    } else {
        q
    }
}

/// A poses file `t,x,y,z,qx,qy,qz,qw` (every number the shortest text
/// that parses back to it) of times `t` (s) and tip poses (row-major 4×4).
pub fn format(t: &[f64], poses: &[[[f64; 4]; 4]]) -> String {
    let columns: Vec<String> = ["t", "x", "y", "z", "qx", "qy", "qz", "qw"].map(String::from).to_vec();
    let rows: Vec<Vec<f64>> = t
        .iter()
        .zip(poses)
        .map(|(t, p)| [*t, p[0][3], p[1][3], p[2][3]].into_iter().chain(quaternion_of(p)).collect())
        .collect();
    csv::format(&columns, &rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternions_round_trip_through_matrices() {
        for q in [[0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0], [0.5, -0.5, 0.5, 0.5], [0.1, 0.7, -0.7, 0.1]] {
            let n = q.iter().map(|v: &f64| v * v).sum::<f64>().sqrt();
            let q = q.map(|v| v / n);
            let r = rotation_of_quaternion(Path::new("p.csv"), 2, q).unwrap();
            let mut m = [[0.0; 4]; 4];
            for i in 0..3 {
                m[i][..3].copy_from_slice(&r[i]);
            }
            let back = quaternion_of(&m);
            let sign = if q[3] < 0.0 || (q[3] == 0.0 && back[0] * q[0] < 0.0) { -1.0 } else { 1.0 };
            for i in 0..4 {
                assert!((back[i] - sign * q[i]).abs() < 1e-15, "{q:?} -> {back:?}");
            }
        }
    }
}
