# owned by the oracle tests
