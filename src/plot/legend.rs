//! Where a panel's legend box goes when the panel leaves the choice to the
//! plot ([`Legend::Best`](super::Legend::Best)): the candidate position
//! whose box covers the fewest points of the drawn lines.

/// A box in pixels, `(x, y)` its upper left corner, relative to the
/// plotting area.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// Left edge (px).
    pub x: i32,
    /// Top edge (px).
    pub y: i32,
    /// Width (px).
    pub w: i32,
    /// Height (px).
    pub h: i32,
}

impl Rect {
    fn contains(&self, (x, y): (i32, i32)) -> bool {
        x >= self.x && x <= self.x + self.w && y >= self.y && y <= self.y + self.h
    }
}

/// Distance of a legend box from the plotting area's edges (px), as
/// plotters places it.
const INSET: i32 = 5;

/// Step of the boxes slid along the edges (px).
const SLIDE: i32 = 8;

/// The candidate boxes of size `(w, h)` in a plotting area of `(width,
/// height)`, in order of preference: the four corners (upper right first),
/// then the middles of the right, left, upper and lower edges, then boxes
/// slid every 8 px down the right and the left edge and along the upper
/// and the lower edge.
pub fn candidates((w, h): (i32, i32), (width, height): (i32, i32)) -> Vec<Rect> {
    let (left, center, right) = (INSET, (width - w) / 2, width - w - INSET);
    let (top, middle, bottom) = (INSET, (height - h) / 2, height - h - INSET);
    let mut at = vec![
        (right, top),
        (left, top),
        (right, bottom),
        (left, bottom),
        (right, middle),
        (left, middle),
        (center, top),
        (center, bottom),
    ];
    let down = |x: i32| (top..=bottom).step_by(SLIDE as usize).map(move |y| (x, y));
    let along = |y: i32| (left..=right).step_by(SLIDE as usize).map(move |x| (x, y));
    at.extend(down(right).chain(down(left)).chain(along(top)).chain(along(bottom)));
    at.into_iter().map(|(x, y)| Rect { x, y, w, h }).collect()
}

/// How many points of the polylines `lines` (pixels) lie in `r`, each
/// segment sampled at least every 2 px so that a long straight segment
/// through the box counts too.
pub fn covered(r: &Rect, lines: &[Vec<(i32, i32)>]) -> usize {
    let mut n = 0;
    for line in lines {
        if let [p] = line.as_slice() {
            n += usize::from(r.contains(*p));
        }
        for s in line.windows(2) {
            let ((x0, y0), (x1, y1)) = (s[0], s[1]);
            let steps = ((x1 - x0).abs().max((y1 - y0).abs()) / 2).max(1);
            // The segment's start; its end is the next segment's start
            // (the last point of the line is counted after the loop).
            n += (0..steps)
                .filter(|k| {
                    let f = f64::from(*k) / f64::from(steps);
                    let p = (x0 + (f * f64::from(x1 - x0)) as i32, y0 + (f * f64::from(y1 - y0)) as i32);
                    r.contains(p)
                })
                .count();
        }
        if line.len() > 1 {
            n += usize::from(r.contains(*line.last().unwrap_or(&(i32::MIN, i32::MIN))));
        }
    }
    n
}

/// The first of `boxes` that covers the fewest points of `lines`.
pub fn best(boxes: &[Rect], lines: &[Vec<(i32, i32)>]) -> Option<Rect> {
    boxes.iter().min_by_key(|r| covered(r, lines)).copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn candidates_sit_inset_in_the_corners_and_middles() {
        let c = candidates((100, 50), (600, 400));
        assert_eq!(c[0], Rect { x: 495, y: 5, w: 100, h: 50 });
        assert_eq!(c[3], Rect { x: 5, y: 345, w: 100, h: 50 });
        assert_eq!(c[4], Rect { x: 495, y: 175, w: 100, h: 50 });
        // Then slid every 8 px: y = 5…341 on both sides, x = 5…493 on top and bottom.
        assert_eq!(c.len(), 8 + 2 * 43 + 2 * 62);
        assert_eq!(c[9], Rect { x: 495, y: 13, w: 100, h: 50 });
    }

    #[test]
    fn the_box_goes_where_the_lines_are_not() {
        let c = candidates((100, 50), (600, 400));
        // A line along the top edge and one down the right edge: the lower
        // left corner is the only free one.
        let lines = vec![vec![(0, 20), (600, 20)], vec![(580, 0), (580, 400)]];
        // Upper right (x 495–595, y 5–55): the samples every 2 px, x = 496…594
        // of the first line and y = 6…54 of the second.
        assert_eq!(covered(&c[0], &lines), 50 + 25);
        assert_eq!(covered(&c[3], &lines), 0);
        assert_eq!(best(&c, &lines), Some(c[3]));
        // Lines along both the top and the bottom edge and one down the
        // middle: the gap on the right edge between them.
        let lines = vec![vec![(0, 20), (600, 20)], vec![(0, 380), (600, 380)], vec![(300, 0), (300, 400)]];
        let r = best(&c, &lines).unwrap();
        assert_eq!((r.x, covered(&r, &lines)), (495, 0), "{r:?}");
        assert!(r.y > 20 && r.y + r.h < 380, "{r:?}");
        // Nothing drawn: the first preference.
        assert_eq!(best(&c, &[]), Some(c[0]));
        // A single marker counts as one point.
        assert_eq!(covered(&c[0], &[vec![(500, 10)]]), 1);
    }
}
