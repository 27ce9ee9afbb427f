kind:	ground
	- x
"unterminated
