#pragma once
// How the game's freed memory goes back to the system (glibc; no-ops elsewhere). Level
// loads, renderers and sessions come and go all through a long session; glibc keeps what
// they free for reuse, and by default it also moves blocks it has once mapped and unmapped
// into the heap from then on (its threshold adapts up to 32 MiB), where they fragment it:
// the soak's resident set then grew with every restart while what was in use did not
// (docs/reliability.md, "The soak").
namespace sw::game {

// At start: large blocks (256 KiB and up) always mapped on their own, so that freeing one
// gives it back at once; the heap's top given back past 1 MiB free.
void keepLargeBlocksOutOfTheHeap();

// After the game dropped a whole renderer or session: the free pages inside the heaps too.
void returnFreedMemory();

} // namespace sw::game
