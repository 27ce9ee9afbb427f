# planning sources
