#pragma once
// SW_MALLOC_REPLACED is defined where a sanitizer brings its own malloc: mallopt,
// malloc_trim and mallinfo2 do not reach it, so tests of what glibc's heap holds skip.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SW_MALLOC_REPLACED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SW_MALLOC_REPLACED 1
#endif
#endif
