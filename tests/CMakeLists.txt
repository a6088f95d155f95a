# Cross-cutting integration tests (see engine/*/test for unit tests).
