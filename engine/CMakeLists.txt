# unipoint_engine: see DESIGN.md; sources arrive with their issue.
