"""Where a plan's programs are made: time-of-day periods, greens (the four-phase synthesis and the
street's own phases), cycles, offsets, green waves and actuation, and the candidate plans built from them."""
