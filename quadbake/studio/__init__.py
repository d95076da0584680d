"""quadbake studio: a local page that bakes as the animator drags (docs/studio.md).

server.py serves the page and its HTTP interface; spec_text.py writes a spec given as JSON as
the YAML file a save writes and every bake reads.
"""
