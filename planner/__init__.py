"""From a forecast to a judged plan: design, search, judge; and the signal-control policies."""
