# sourced by source-loop-a.hp: sourcing it back closes the loop
source source-loop-a.hp
