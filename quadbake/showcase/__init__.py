"""The bundled presets baked and shown, above the API: the preset tables of the docs
(preset_table.py, `--preset-table`) and their pictures (figures.py, `make figures`)."""
