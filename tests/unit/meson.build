# owned by the unit tests
