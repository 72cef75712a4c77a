# Graspable household objects the simulator can place: one entry per detector label.
# size_m: box [x, y, z], cylinder [diameter, height] (upright), sphere [diameter], all metres;
# boxes lie on their largest face with x the long side. Sizes and masses are those of typical
# real items (packaging, retail listings, standards such as the ITF ball and the 330 ml can).
# friction: Coulomb coefficient against the table and pads; rgba: the item's dominant colour.
# graspable: false marks items wider than the 85 mm gripper stroke in every horizontal direction.
objects:
  # -- food and drink --------------------------------------------------------------------
  apple:          {shape: sphere,   size_m: [0.075],              mass_kg: 0.18,  friction: 0.8, rgba: [0.78, 0.10, 0.12, 1]}
  orange:         {shape: sphere,   size_m: [0.075],              mass_kg: 0.20,  friction: 0.8, rgba: [0.98, 0.55, 0.05, 1]}
  lemon:          {shape: sphere,   size_m: [0.060],              mass_kg: 0.10,  friction: 0.8, rgba: [0.97, 0.90, 0.20, 1]}
  banana:         {shape: box,      size_m: [0.190, 0.040, 0.035], mass_kg: 0.12, friction: 0.8, rgba: [0.96, 0.84, 0.25, 1]}
  carrot:         {shape: box,      size_m: [0.180, 0.032, 0.030], mass_kg: 0.07, friction: 0.8, rgba: [0.93, 0.45, 0.10, 1]}
  croissant:      {shape: box,      size_m: [0.140, 0.060, 0.045], mass_kg: 0.06, friction: 0.9, rgba: [0.85, 0.62, 0.30, 1]}
  muffin:         {shape: cylinder, size_m: [0.070, 0.070],        mass_kg: 0.11, friction: 0.9, rgba: [0.45, 0.28, 0.15, 1]}
  water bottle:   {shape: cylinder, size_m: [0.065, 0.220],        mass_kg: 0.52, friction: 0.6, rgba: [0.62, 0.80, 0.95, 1]}
  soda can:       {shape: cylinder, size_m: [0.066, 0.122],        mass_kg: 0.37, friction: 0.5, rgba: [0.80, 0.05, 0.08, 1]}
  milk carton:    {shape: box,      size_m: [0.065, 0.065, 0.160], mass_kg: 0.52, friction: 0.7, rgba: [0.95, 0.96, 0.98, 1]}
  juice box:      {shape: box,      size_m: [0.062, 0.040, 0.105], mass_kg: 0.22, friction: 0.7, rgba: [0.30, 0.70, 0.20, 1]}
  # -- kitchen and table -----------------------------------------------------------------
  mug:            {shape: cylinder, size_m: [0.080, 0.095],        mass_kg: 0.32, friction: 0.7, rgba: [0.90, 0.88, 0.82, 1]}
  # two of a kind, told apart by colour: a person must be asked which one ("a mug, please")
  red mug:        {shape: cylinder, size_m: [0.080, 0.095],        mass_kg: 0.32, friction: 0.7, rgba: [0.80, 0.12, 0.10, 1]}
  blue mug:       {shape: cylinder, size_m: [0.080, 0.095],        mass_kg: 0.32, friction: 0.7, rgba: [0.15, 0.30, 0.80, 1]}
  cup:            {shape: cylinder, size_m: [0.075, 0.090],        mass_kg: 0.08, friction: 0.7, rgba: [0.60, 0.42, 0.28, 1]}
  glass:          {shape: cylinder, size_m: [0.070, 0.120],        mass_kg: 0.25, friction: 0.5, rgba: [0.80, 0.90, 0.92, 1]}
  fork:           {shape: box,      size_m: [0.190, 0.025, 0.015], mass_kg: 0.04, friction: 0.6, rgba: [0.78, 0.79, 0.82, 1]}
  spoon:          {shape: box,      size_m: [0.170, 0.035, 0.015], mass_kg: 0.04, friction: 0.6, rgba: [0.74, 0.75, 0.78, 1]}
  kitchen knife:  {shape: box,      size_m: [0.300, 0.030, 0.020], mass_kg: 0.12, friction: 0.6, rgba: [0.18, 0.18, 0.20, 1]}
  salt shaker:    {shape: cylinder, size_m: [0.040, 0.090],        mass_kg: 0.10, friction: 0.7, rgba: [0.97, 0.97, 0.97, 1]}
  pepper shaker:  {shape: cylinder, size_m: [0.040, 0.090],        mass_kg: 0.10, friction: 0.7, rgba: [0.22, 0.20, 0.20, 1]}
  sponge:         {shape: box,      size_m: [0.110, 0.070, 0.040], mass_kg: 0.02, friction: 1.0, rgba: [0.98, 0.85, 0.10, 1]}
  spray bottle:   {shape: cylinder, size_m: [0.075, 0.250],        mass_kg: 0.55, friction: 0.7, rgba: [0.20, 0.65, 0.45, 1]}
  bowl:           {shape: cylinder, size_m: [0.160, 0.060],        mass_kg: 0.35, friction: 0.7, rgba: [0.85, 0.30, 0.25, 1], graspable: false}
  plate:          {shape: cylinder, size_m: [0.250, 0.020],        mass_kg: 0.55, friction: 0.6, rgba: [0.96, 0.96, 0.94, 1], graspable: false}
  # -- tools -----------------------------------------------------------------------------
  screwdriver:    {shape: box,      size_m: [0.220, 0.030, 0.030], mass_kg: 0.12, friction: 0.8, rgba: [0.95, 0.75, 0.05, 1]}
  hammer:         {shape: box,      size_m: [0.300, 0.050, 0.035], mass_kg: 0.60, friction: 0.8, rgba: [0.55, 0.35, 0.18, 1]}
  wrench:         {shape: box,      size_m: [0.200, 0.040, 0.012], mass_kg: 0.20, friction: 0.7, rgba: [0.66, 0.68, 0.70, 1]}
  pliers:         {shape: box,      size_m: [0.180, 0.050, 0.020], mass_kg: 0.25, friction: 0.8, rgba: [0.15, 0.35, 0.80, 1]}
  tape measure:   {shape: box,      size_m: [0.070, 0.040, 0.070], mass_kg: 0.25, friction: 0.8, rgba: [0.98, 0.80, 0.05, 1]}
  scissors:       {shape: box,      size_m: [0.200, 0.080, 0.015], mass_kg: 0.09, friction: 0.7, rgba: [0.90, 0.15, 0.15, 1]}
  flashlight:     {shape: box,      size_m: [0.150, 0.035, 0.035], mass_kg: 0.15, friction: 0.8, rgba: [0.10, 0.10, 0.12, 1]}
  utility knife:  {shape: box,      size_m: [0.150, 0.030, 0.020], mass_kg: 0.10, friction: 0.8, rgba: [0.98, 0.60, 0.05, 1]}
  duct tape:      {shape: cylinder, size_m: [0.110, 0.048],        mass_kg: 0.30, friction: 0.8, rgba: [0.60, 0.62, 0.64, 1], graspable: false}
  oil can:        {shape: cylinder, size_m: [0.070, 0.150],        mass_kg: 0.45, friction: 0.6, rgba: [0.10, 0.30, 0.15, 1]}
  # -- office and study ------------------------------------------------------------------
  pen:            {shape: box,      size_m: [0.140, 0.012, 0.012], mass_kg: 0.015, friction: 0.7, rgba: [0.10, 0.20, 0.70, 1]}
  marker:         {shape: box,      size_m: [0.135, 0.020, 0.020], mass_kg: 0.020, friction: 0.7, rgba: [0.05, 0.05, 0.05, 1]}
  stapler:        {shape: box,      size_m: [0.160, 0.040, 0.060], mass_kg: 0.30, friction: 0.8, rgba: [0.15, 0.15, 0.17, 1]}
  notebook:       {shape: box,      size_m: [0.140, 0.080, 0.012], mass_kg: 0.10, friction: 0.7, rgba: [0.15, 0.40, 0.25, 1]}
  book:           {shape: box,      size_m: [0.230, 0.155, 0.030], mass_kg: 0.50, friction: 0.7, rgba: [0.50, 0.10, 0.15, 1], graspable: false}
  eraser:         {shape: box,      size_m: [0.060, 0.025, 0.012], mass_kg: 0.02, friction: 0.9, rgba: [0.95, 0.70, 0.75, 1]}
  glue stick:     {shape: cylinder, size_m: [0.030, 0.110],        mass_kg: 0.04, friction: 0.7, rgba: [0.95, 0.95, 0.30, 1]}
  calculator:     {shape: box,      size_m: [0.160, 0.080, 0.020], mass_kg: 0.15, friction: 0.8, rgba: [0.25, 0.25, 0.28, 1]}
  sticky notes:   {shape: box,      size_m: [0.076, 0.076, 0.020], mass_kg: 0.05, friction: 0.7, rgba: [0.98, 0.95, 0.35, 1]}
  # -- living room and bedroom -----------------------------------------------------------
  tv remote:      {shape: box,      size_m: [0.180, 0.050, 0.025], mass_kg: 0.15, friction: 0.8, rgba: [0.08, 0.08, 0.09, 1]}
  phone:          {shape: box,      size_m: [0.150, 0.072, 0.010], mass_kg: 0.18, friction: 0.7, rgba: [0.20, 0.22, 0.26, 1]}
  wallet:         {shape: box,      size_m: [0.110, 0.080, 0.020], mass_kg: 0.10, friction: 0.8, rgba: [0.35, 0.20, 0.10, 1]}
  keys:           {shape: box,      size_m: [0.080, 0.030, 0.012], mass_kg: 0.05, friction: 0.6, rgba: [0.70, 0.65, 0.45, 1]}
  glasses case:   {shape: box,      size_m: [0.160, 0.065, 0.040], mass_kg: 0.08, friction: 0.8, rgba: [0.10, 0.25, 0.45, 1]}
  candle:         {shape: cylinder, size_m: [0.070, 0.090],        mass_kg: 0.30, friction: 0.7, rgba: [0.96, 0.92, 0.80, 1]}
  lighter:        {shape: box,      size_m: [0.080, 0.025, 0.012], mass_kg: 0.02, friction: 0.7, rgba: [0.85, 0.10, 0.35, 1]}
  alarm clock:    {shape: box,      size_m: [0.100, 0.060, 0.100], mass_kg: 0.25, friction: 0.8, rgba: [0.92, 0.92, 0.90, 1]}
  tennis ball:    {shape: sphere,   size_m: [0.067],               mass_kg: 0.058, friction: 0.9, rgba: [0.80, 0.90, 0.20, 1]}
  tissue box:     {shape: box,      size_m: [0.240, 0.120, 0.090], mass_kg: 0.20, friction: 0.8, rgba: [0.55, 0.75, 0.85, 1], graspable: false}
  # -- bathroom ---------------------------------------------------------------------------
  toothbrush:     {shape: box,      size_m: [0.190, 0.020, 0.020], mass_kg: 0.02, friction: 0.7, rgba: [0.35, 0.70, 0.90, 1]}
  toothpaste:     {shape: box,      size_m: [0.190, 0.045, 0.035], mass_kg: 0.12, friction: 0.7, rgba: [0.95, 0.95, 0.98, 1]}
  soap bar:       {shape: box,      size_m: [0.090, 0.060, 0.030], mass_kg: 0.11, friction: 0.5, rgba: [0.95, 0.80, 0.82, 1]}
  shampoo bottle: {shape: box,      size_m: [0.070, 0.045, 0.200], mass_kg: 0.45, friction: 0.6, rgba: [0.10, 0.55, 0.60, 1]}
  hand sanitizer: {shape: box,      size_m: [0.060, 0.040, 0.150], mass_kg: 0.30, friction: 0.6, rgba: [0.70, 0.85, 0.95, 1]}
  comb:           {shape: box,      size_m: [0.180, 0.035, 0.010], mass_kg: 0.02, friction: 0.7, rgba: [0.20, 0.20, 0.22, 1]}
  hairbrush:      {shape: box,      size_m: [0.220, 0.060, 0.040], mass_kg: 0.10, friction: 0.8, rgba: [0.60, 0.30, 0.60, 1]}
  # -- nursery and sickroom --------------------------------------------------------------
  baby bottle:    {shape: cylinder, size_m: [0.060, 0.170],        mass_kg: 0.20, friction: 0.7, rgba: [0.92, 0.92, 0.96, 1]}
  pacifier:       {shape: box,      size_m: [0.060, 0.045, 0.030], mass_kg: 0.015, friction: 0.9, rgba: [0.95, 0.55, 0.70, 1]}
  teddy bear:     {shape: box,      size_m: [0.110, 0.080, 0.160], mass_kg: 0.15, friction: 1.0, rgba: [0.60, 0.40, 0.22, 1]}
  toy car:        {shape: box,      size_m: [0.100, 0.045, 0.035], mass_kg: 0.08, friction: 0.8, rgba: [0.10, 0.40, 0.90, 1]}
  rubber duck:    {shape: box,      size_m: [0.090, 0.070, 0.080], mass_kg: 0.03, friction: 0.9, rgba: [1.00, 0.85, 0.00, 1]}
  rattle:         {shape: box,      size_m: [0.120, 0.040, 0.040], mass_kg: 0.05, friction: 0.8, rgba: [0.55, 0.80, 0.60, 1]}
  toy block:      {shape: box,      size_m: [0.050, 0.050, 0.050], mass_kg: 0.04, friction: 0.8, rgba: [0.90, 0.20, 0.20, 1]}
  pill bottle:    {shape: cylinder, size_m: [0.040, 0.075],        mass_kg: 0.05, friction: 0.7, rgba: [0.95, 0.55, 0.10, 1]}
  thermometer:    {shape: box,      size_m: [0.130, 0.020, 0.012], mass_kg: 0.02, friction: 0.7, rgba: [0.90, 0.92, 0.95, 1]}
  cough syrup:    {shape: cylinder, size_m: [0.055, 0.140],        mass_kg: 0.20, friction: 0.6, rgba: [0.45, 0.22, 0.10, 1]}
  bandage roll:   {shape: cylinder, size_m: [0.060, 0.050],        mass_kg: 0.03, friction: 0.9, rgba: [0.97, 0.95, 0.92, 1]}
