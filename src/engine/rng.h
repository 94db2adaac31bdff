/* rng.h - a small, well-defined pseudo-random generator for the studies.
 *
 * xoshiro256** 1.0 (Blackman and Vigna, 2018; public domain) seeded by
 * splitmix64 (Steele, Lea and Flood, 2014), so the numbers depend only on
 * the seed, never on the platform or the C library.  Each Monte-Carlo
 * sample gets a stream of its own, rng_stream(seed, i), so sample i is
 * the same whatever the sample count and however the run is cut.
 * Normal deviates by the Box-Muller transform (its cosine branch).
 * No I/O. */
#ifndef HP_RNG_H
#define HP_RNG_H

#include <stdint.h>

struct rng { uint64_t s[4]; };

/* The splitmix64 step: advances *x and returns the next output. */
uint64_t rng_splitmix64(uint64_t *x);
/* A generator whose state is four splitmix64 outputs from seed. */
void rng_seed(struct rng *g, uint64_t seed);
/* The stream of sample i of a study seeded with seed: rng_seed of
 * seed XOR the splitmix64 output of i. */
void rng_stream(struct rng *g, uint64_t seed, uint64_t i);
uint64_t rng_next(struct rng *g);
/* Uniform in [0, 1) with 53 random bits. */
double rng_uniform(struct rng *g);
/* Standard normal: sqrt(-2 ln u1) cos(2 pi u2), u1 in (0, 1]. */
double rng_normal(struct rng *g);

#endif
