fragmesh_add_library(imaging SOURCES ImageIO.cpp LINKS fragmesh::geometry)
