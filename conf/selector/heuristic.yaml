# The paper's heuristic: C3D if |C3D| <= omega and depth confidence >= alpha, else C2D.
plugin: heuristic
omega: 10                    # most parts a 3D decomposition may have to be chosen
alpha: 0.85                  # least depth confidence (fraction of mask pixels with good depth) for 3D
