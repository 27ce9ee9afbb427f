# world sources
