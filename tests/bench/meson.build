# owned by the bench tests
