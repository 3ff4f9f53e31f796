//! metachron-asl (work in progress).
