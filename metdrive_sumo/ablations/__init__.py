"""The paper's Tables I–III in SUMO: every variant trained on one shared expert collect with several
training seeds, each checkpoint evaluated on a route suite (SUMO-Longest6), and the tables written
next to the paper's numbers. Every stage is resumable: rerunning the command continues the run."""
