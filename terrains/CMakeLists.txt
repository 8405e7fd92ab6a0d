# unipoint_terrains: see DESIGN.md; sources arrive with their issue.
