find_package(Threads REQUIRED)
fragmesh_add_library(phantom
  SOURCES Fracture.cpp Noise.cpp Phantom.cpp PhantomKind.cpp Random.cpp Scene.cpp SceneLayout.cpp
          Shapes.cpp Tissue.cpp
  LINKS fragmesh::geometry Threads::Threads)
