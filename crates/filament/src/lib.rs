//! metachron-filament (work in progress).
