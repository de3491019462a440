# Shape graph (paper Sec. III-B.2): one primitive per convex part, attributes, contact edges.
plugin: shape_graph
epsilon: 0.08                # simplification tolerance, fraction of sqrt(part area); 3 points -> triangle
circle_threshold: 0.9        # circle when area / min-enclosing-circle area >= this
ellipse_margin: 0.0          # ellipse only when its IoU beats the rectangle's by more than this
contact_tolerance_px: 2.0    # outlines at most this far apart (px) are connected by an edge
extent_trim: 0.02            # quantile trimmed at each end when measuring length/width from points
min_points: 10               # fewest valid 3D points a part needs for cm attributes
contact_neighbors: 5         # nearest object points whose median depth places a contact end in 3D
