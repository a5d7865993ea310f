"""Pictures of the robot and its solutions: ``scene`` (what is drawn, and each solution's branch
flags), ``browser`` (the 3D view of ``ikgen show``, MeshCat in one HTML page), ``report`` (the
derivation as HTML or PDF), ``figures`` (matplotlib) and ``serve`` (the page on localhost)."""
