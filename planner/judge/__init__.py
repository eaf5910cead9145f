"""Where a plan is judged before anyone sees it: the safety constraints, the conflict monitor on the
exported programs, the verdict, and keep-or-change against the street's programs."""
