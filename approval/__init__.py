"""The approval gate between a judged plan and the street: an engineer's decision, checked against the
run folder it was made on, logged, and the approved plan published to the district's active/."""
