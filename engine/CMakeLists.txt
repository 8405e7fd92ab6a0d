# unipoint_engine: see DESIGN.md; sources arrive with their issue.
# ENGINEERS WORKING IN PARALLEL: read /work/main/.notes/PARALLEL_WORK.md FIRST (own build folder,
# commit only your own paths with `git commit -- <paths>`, never `git add -A`, report by 06:30 UTC).
