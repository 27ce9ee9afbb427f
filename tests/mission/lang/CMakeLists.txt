# tests of the mission language
