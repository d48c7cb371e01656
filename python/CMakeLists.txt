# Python bindings (issue 13): see python/README.md
