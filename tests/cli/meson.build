# owned by the cli tests
