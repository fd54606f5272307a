//! The monotonic clock and absolute-deadline sleep the pacer needs: on
//! Linux `clock_gettime` and `clock_nanosleep(CLOCK_MONOTONIC,
//! TIMER_ABSTIME)`, so a late wake-up does not shift the next deadline;
//! elsewhere `Instant` and a relative sleep to the same absolute deadline.

/// Seconds on the monotonic clock since an arbitrary origin.
#[cfg(target_os = "linux")]
pub fn now() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; CLOCK_MONOTONIC exists on
    // every Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    debug_assert_eq!(rc, 0);
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Sleeps until `deadline` [s] on the clock of [`now`]; returns at once
/// when it has passed.
#[cfg(target_os = "linux")]
pub fn sleep_until(deadline: f64) {
    let secs = deadline.floor();
    let ts = libc::timespec {
        tv_sec: secs as libc::time_t,
        tv_nsec: ((deadline - secs) * 1e9) as libc::c_long,
    };
    loop {
        // SAFETY: `ts` is a valid timespec; no remaining time is asked for
        // with TIMER_ABSTIME.
        let rc = unsafe {
            libc::clock_nanosleep(
                libc::CLOCK_MONOTONIC,
                libc::TIMER_ABSTIME,
                &ts,
                std::ptr::null_mut(),
            )
        };
        // A signal interrupts the sleep (EINTR): sleep on to the same deadline.
        if rc != libc::EINTR {
            return;
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn origin() -> std::time::Instant {
    static ORIGIN: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    *ORIGIN.get_or_init(std::time::Instant::now)
}

/// Seconds on the monotonic clock since an arbitrary origin.
#[cfg(not(target_os = "linux"))]
pub fn now() -> f64 {
    origin().elapsed().as_secs_f64()
}

/// Sleeps until `deadline` [s] on the clock of [`now`].
#[cfg(not(target_os = "linux"))]
pub fn sleep_until(deadline: f64) {
    let left = deadline - now();
    if left > 0.0 {
        std::thread::sleep(std::time::Duration::from_secs_f64(left));
    }
}
