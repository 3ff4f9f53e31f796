//! metachron-axoneme (work in progress).
