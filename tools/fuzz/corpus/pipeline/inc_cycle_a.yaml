include: inc_cycle_b.yaml
