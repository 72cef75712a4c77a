# Several labels fit and nothing picks one: the robot asks "which one?" (respond with the
# candidates). Colour variants are asked for by the kind ({base}); kinds ({kind}) by a kind noun.
base:
  - can you pass me the {base}
  - get me the {base} please
  - the {base}
  - i want a {base}
  - grab the {base} for me
  - hand me that {base}
  - could i have the {base}
  - bring me a {base}
  - um the {base}
  - "{base} please"
  - i need the {base}
  - pass the {base} over
kind:
  - can i have {kind}
  - i'd like {kind}
  - get me {kind} please
  - "{kind} please"
  - could you grab me {kind}
  - i could use {kind}
  - bring me {kind}
  - i want {kind}
# Kinds asked for by one word that several labels share ("a soda" with a cola can and a lemon
# soda); labels are used as they are, whether or not the knowledge base knows them.
groups:
  - {kind: [a soda, a fizzy drink, a can of pop], labels: [cola can, lemon soda, orange soda, root beer can], category: drink}
  - {kind: [some juice, a juice, a glass of juice], labels: [orange juice, apple juice, grape juice, cranberry juice], category: drink}
  - {kind: [a beer, a cold beer], labels: [lager can, ale bottle, stout can], category: drink}
  - {kind: [some tea, a tea bag], labels: [green tea, black tea, mint tea, chamomile tea], category: drink}
  - {kind: [a yogurt, some yoghurt], labels: [strawberry yogurt, plain yogurt, vanilla yogurt], category: food}
  - {kind: [some crisps, a bag of chips], labels: [salted crisps, cheese crisps, paprika crisps], category: food}
  - {kind: [a pen], labels: [ballpoint pen, gel pen, felt pen], category: stationery}
  - {kind: [a knife], labels: [bread knife, paring knife, butter knife], category: kitchenware}
  - {kind: [a ball], labels: [tennis ball, football, basketball, bouncy ball], category: sports}
  - {kind: [a cable, a charging cable], labels: [usb-c cable, lightning cable, micro usb cable], category: electronics}
  - {kind: [some sauce], labels: [ketchup bottle, mustard bottle, hot sauce, soy sauce], category: food}
  - {kind: [a cereal, some cereal], labels: [corn flakes, granola, muesli], category: food}
  - {kind: [a screwdriver], labels: [flathead screwdriver, phillips screwdriver, precision screwdriver], category: tool}
  - {kind: [a brush], labels: [hairbrush, paint brush, toothbrush], category: toiletry}
  - {kind: [some chocolate, a chocolate bar], labels: [milk chocolate, dark chocolate, white chocolate], category: food}
