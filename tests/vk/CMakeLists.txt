# The Vulkan layer on its own: device memory placed in shared blocks, descriptor sets from
# growable pools.
obscura_add_gtest(vk_tests memory_allocator_test.cpp descriptor_allocator_test.cpp)
