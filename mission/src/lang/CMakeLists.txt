# The mission language: lexer, parser, builder, loader, diagnostics, values, registry.
