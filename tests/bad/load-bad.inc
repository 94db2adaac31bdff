# loaded by load-bad.hp: the bad line is line 4
type macpherson
set radius 310
point Q 1 2 3
point A 1 2 3
