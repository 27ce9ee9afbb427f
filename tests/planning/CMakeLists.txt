# tests for planning
