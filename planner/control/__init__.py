"""Signal control as a policy sees it: the phases it chooses among, its observation, the prompt and
the answer, messages between signals, and the rollout that drives SUMO with it."""
