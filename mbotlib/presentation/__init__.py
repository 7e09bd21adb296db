"""The presentation layer: what the book's notebooks show.

``plotting`` (figure style, notebook setup, thesis tables and equations as Markdown),
``diagrams`` (block diagrams) and ``viz`` (the meshcat 3-D scenes).  Only this package imports
IPython, meshcat or Sphinx.
"""
