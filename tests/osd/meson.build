# owned by the osd tests
