"""Distributed evaluation over zenoh: a coordinator holds the run ledger, workers on any machine pull jobs."""
