"""Training a district's own policy (the paper's two-stage recipe at CPU scale): stage 1 supervised on
lookahead-teacher labels, expert samples and templated incidents; stage 2 GRPO on the same prompts."""
