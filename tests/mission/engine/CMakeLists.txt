# tests of the mission engine
