# unipoint_robots: see DESIGN.md; sources arrive with their issue.
