# perception: see ../DESIGN notes in docs/architecture.md; built by its issue.
