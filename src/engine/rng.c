/* rng.c - xoshiro256** seeded by splitmix64; uniform and normal deviates. */
#include "rng.h"

#include <math.h>

uint64_t rng_splitmix64(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15u);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

void rng_seed(struct rng *g, uint64_t seed)
{
	for (int i = 0; i < 4; i++)
		g->s[i] = rng_splitmix64(&seed);
}

void rng_stream(struct rng *g, uint64_t seed, uint64_t i)
{
	rng_seed(g, seed ^ rng_splitmix64(&i));
}

static uint64_t rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

uint64_t rng_next(struct rng *g)
{
	uint64_t *s = g->s, r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return r;
}

double rng_uniform(struct rng *g)
{
	return (double)(rng_next(g) >> 11) * 0x1.0p-53;
}

double rng_normal(struct rng *g)
{
	double u1 = 1.0 - rng_uniform(g), u2 = rng_uniform(g);
	return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}
