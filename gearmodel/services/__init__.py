"""Services over the public analyses: the on-disk results store and the cached
analyses, two-parameter regime maps and the dask runner. Imports
:mod:`gearmodel.api` and below, never the book."""
