# of_memory: big-array memory for the readers and the mesh build (recycled
# blocks, huge-page advice, an allocator that leaves resized elements unset).
# One shared library: the kept blocks are one pool for the whole process.
openflipper_add_library(of_memory SOURCES recycled_blocks.cpp)
