include: inc_cycle_a.yaml
