"""Traffic-light failure-case studies: per-encounter logs and verdicts, staged encounters, signal faults."""
