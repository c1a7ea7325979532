//! The program's state machine, without any graphics: which axis spins, the three angles,
//! and what buttons, keys and ticks do to them (the lecture's `mouse` and `spincube`).

use std::time::Duration;

/// The degrees added per tick, as in the lecture's idle callback.
pub const DEGREES_PER_TICK: f32 = 2.0;

/// The spinning cube's state: `theta[axis]` grows on every tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spin {
    /// The angles about x, y and z, in degrees, each in `[0, 360)`.
    pub theta: [f32; 3],
    /// The axis that spins: 0 = x, 1 = y, 2 = z.
    pub axis: usize,
    /// Paused: ticks do nothing.
    pub paused: bool,
}

/// A mouse button, as GLUT names them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Button {
    Left,
    Middle,
    Right,
}

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    /// Nothing this program knows.
    None,
    /// The state changed (axis, pause or reset).
    Changed,
    /// Quit.
    Quit,
}

impl Default for Spin {
    fn default() -> Self {
        Self::new()
    }
}

impl Spin {
    /// All angles 0, spinning about z (the lecture's `axis = 2`).
    pub fn new() -> Self {
        Self { theta: [0.0; 3], axis: 2, paused: false }
    }

    /// Starts from given angles and axis.
    pub fn with(theta: [f32; 3], axis: usize) -> Self {
        Self { theta, axis: axis.min(2), paused: false }
    }

    /// The lecture's `mouse`: a button going down selects axis 0, 1 or 2; releases do nothing.
    pub fn mouse(&mut self, button: Button, down: bool) {
        if down {
            self.axis = match button {
                Button::Left => 0,
                Button::Middle => 1,
                Button::Right => 2,
            };
        }
    }

    /// The lecture's `spincube`: `theta[axis] += 2; if (theta[axis] >= 360) theta[axis] -= 360`.
    pub fn tick(&mut self) {
        if self.paused {
            return;
        }
        let t = &mut self.theta[self.axis];
        *t += DEGREES_PER_TICK;
        if *t >= 360.0 {
            *t -= 360.0;
        }
    }

    /// Keys for people without a three-button mouse: x, y, z choose the axis, space pauses
    /// and resumes, r resets the angles, Esc or q quits.
    pub fn key(&mut self, key: &str) -> KeyAction {
        match key {
            "x" | "X" => self.axis = 0,
            "y" | "Y" => self.axis = 1,
            "z" | "Z" => self.axis = 2,
            " " => self.paused = !self.paused,
            "r" | "R" => self.theta = [0.0; 3],
            "q" | "Q" | "Escape" => return KeyAction::Quit,
            _ => return KeyAction::None,
        }
        KeyAction::Changed
    }

    /// A one-line description, for the window title and the log.
    pub fn describe(&self) -> String {
        let name = ["x", "y", "z"][self.axis];
        let [a, b, c] = self.theta;
        let paused = if self.paused { " (paused)" } else { "" };
        format!("spincube: axis {name}, theta {a:.0} {b:.0} {c:.0}{paused}")
    }
}

/// Turns elapsed time into ticks at a steady rate, so the spin does not follow the frame
/// rate.
#[derive(Clone, Copy, Debug)]
pub struct Ticker {
    period: Duration,
    owed: Duration,
}

impl Ticker {
    /// `ticks_per_second` ticks each second (at least 1).
    pub fn new(ticks_per_second: u32) -> Self {
        Self { period: Duration::from_secs(1) / ticks_per_second.max(1), owed: Duration::ZERO }
    }

    /// The time between ticks.
    #[cfg(test)]
    pub fn period(&self) -> Duration {
        self.period
    }

    /// The number of ticks due after `elapsed` more time. After a long stall (over a
    /// quarter of a second) the backlog is dropped rather than spun through at once.
    pub fn advance(&mut self, elapsed: Duration) -> u32 {
        self.owed += elapsed;
        if self.owed > Duration::from_millis(250) {
            self.owed = self.period;
        }
        let mut n = 0;
        while self.owed >= self.period {
            self.owed -= self.period;
            n += 1;
        }
        n
    }

    /// How long until the next tick is due.
    pub fn until_next(&self) -> Duration {
        self.period.saturating_sub(self.owed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_z_at_zero() {
        let s = Spin::new();
        assert_eq!((s.theta, s.axis, s.paused), ([0.0; 3], 2, false));
    }

    #[test]
    fn buttons_choose_the_axis_on_press_only() {
        let mut s = Spin::new();
        s.mouse(Button::Left, true);
        assert_eq!(s.axis, 0);
        s.mouse(Button::Middle, false); // a release
        assert_eq!(s.axis, 0);
        s.mouse(Button::Middle, true);
        assert_eq!(s.axis, 1);
        s.mouse(Button::Right, true);
        assert_eq!(s.axis, 2);
    }

    #[test]
    fn ticks_add_two_degrees_to_the_chosen_axis() {
        let mut s = Spin::new();
        s.tick();
        s.tick();
        assert_eq!(s.theta, [0.0, 0.0, 4.0]);
        s.mouse(Button::Left, true);
        s.tick();
        assert_eq!(s.theta, [2.0, 0.0, 4.0]);
    }

    #[test]
    fn angles_wrap_at_360() {
        let mut s = Spin::with([0.0, 0.0, 358.0], 2);
        s.tick();
        assert_eq!(s.theta[2], 0.0);
        let mut s = Spin::with([359.0, 0.0, 0.0], 0);
        s.tick();
        assert_eq!(s.theta[0], 1.0);
        // 180 ticks are a full turn, back to the start exactly.
        let mut s = Spin::new();
        for _ in 0..180 {
            s.tick();
        }
        assert_eq!(s.theta, [0.0; 3]);
    }

    #[test]
    fn keys() {
        let mut s = Spin::new();
        assert_eq!(s.key("x"), KeyAction::Changed);
        assert_eq!(s.axis, 0);
        assert_eq!(s.key("y"), KeyAction::Changed);
        assert_eq!(s.axis, 1);
        s.tick();
        assert_eq!(s.key(" "), KeyAction::Changed);
        s.tick();
        assert_eq!(s.theta, [0.0, 2.0, 0.0]); // paused
        s.key(" ");
        s.tick();
        assert_eq!(s.theta, [0.0, 4.0, 0.0]);
        assert_eq!(s.key("r"), KeyAction::Changed);
        assert_eq!(s.theta, [0.0; 3]);
        assert_eq!(s.key("q"), KeyAction::Quit);
        assert_eq!(s.key("Escape"), KeyAction::Quit);
        assert_eq!(s.key("w"), KeyAction::None);
        assert!(s.describe().contains("axis y"));
    }

    #[test]
    fn ticker_runs_at_a_steady_rate() {
        let mut t = Ticker::new(60);
        // 60 ticks in a second, however the second is cut up.
        let mut n = 0;
        for _ in 0..100 {
            n += t.advance(Duration::from_millis(10));
        }
        assert_eq!(n, 60);
        let mut t = Ticker::new(60);
        let n: u32 = (0..10).map(|_| t.advance(Duration::from_millis(100))).sum();
        assert_eq!(n, 60);
        // A long stall does not spin through the backlog.
        let mut t = Ticker::new(60);
        assert_eq!(t.advance(Duration::from_secs(5)), 1);
        assert!(t.until_next() <= t.period());
    }
}
