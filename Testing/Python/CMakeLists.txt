# pvpython pipeline tests
