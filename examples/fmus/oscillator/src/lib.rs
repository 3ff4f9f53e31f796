//! Mass-spring oscillator test FMU (work in progress).
