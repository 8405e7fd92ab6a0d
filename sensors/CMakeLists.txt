# unipoint_sensors: see DESIGN.md; sources arrive with their issue.
