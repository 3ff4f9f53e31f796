//! metachron-fmi (work in progress).
