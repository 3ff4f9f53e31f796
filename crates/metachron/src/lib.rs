//! metachron (work in progress).
