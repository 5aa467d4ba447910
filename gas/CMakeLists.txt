# gas module: see README.md. Filled in by its issue.
