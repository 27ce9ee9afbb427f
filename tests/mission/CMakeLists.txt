# tests for mission
