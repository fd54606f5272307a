//! A progress bar on the terminal, as an observer of the step loop.

use stewart_app::scenario::Scenario;
use stewart_rig::prelude::*;

/// Shows the periods run so far, redrawn every 100 periods.
pub struct Progress {
    bar: indicatif::ProgressBar,
    count: usize,
}

impl Progress {
    /// A bar for `scenario`'s periods; hidden when `quiet`.
    pub fn new(scenario: &Scenario, quiet: bool) -> Self {
        let total = (scenario.duration / scenario.period).round() as u64;
        let bar = if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            indicatif::ProgressBar::new(total)
        };
        bar.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} periods ({eta})")
                .expect("valid template")
                .progress_chars("=> "),
        );
        bar.set_message(scenario.name.clone());
        Self { bar, count: 0 }
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

impl Observer for Progress {
    fn on_period(
        &mut self,
        _sample: &SensorSample,
        _reference: &Reference,
        _command: &ValveCommand,
        _controller: &dyn Controller,
    ) {
        self.count += 1;
        if self.count.is_multiple_of(100) {
            self.bar.set_position(self.count as u64);
        }
    }
}
