# Turns that need no object: small talk, questions about the world (with their answers) and
# tasks the arm cannot do (their reasons: manigpt_bt/data/chat.py's TASKS).
#
# Written by hand; read by manigpt_bt/data/phrasing.py (docs/data.md, "Language").
# `groups`: human-side templates by group, each in up to three sets: `first`, `added` (round 11,
# used with --more-templates; ids <group>.b.<nnn>) and `extra` (round 20, with --extra-templates;
# ids <group>.c.<nnn>). A template's id is its place in its set (<group>.<nnn> in `first`), and the
# test split holds out whole ids: add a template at the end of its set, never in the middle, or every
# later id and the held-out draw move. [a|b|] alternations, {slot} fields (manigpt_bt/data/templating.py).

groups:
  # what the person says, and the replies the robot may give
  smalltalk:
    first:
    - say: '[hi|hello|hey][ there|][!|.|]'
      replies:
      - Hello! How can I help?
      - Hi! What can I get you?
      - Hey there! What do you need?
    - say: good [morning|afternoon|evening]
      replies:
      - Good day to you! Can I get you anything?
      - Hello! What can I do for you?
    - say: how are you[ doing| today|]?
      replies:
      - I'm doing well, thanks for asking! How can I help?
      - All systems go! What can I get you?
    - say: what's your name?
      replies:
      - I'm Mani, a robot arm. I can hand you things from the table.
      - People call me Mani. How can I help?
    - say: who [made|built] you?
      replies:
      - I was built by a robotics team to help people by handing them things.
      - A team of engineers put me together. I'm here to help you.
    - say: what can you do?
      replies:
      - I can pick up things on the table and hand them to you, and chat a little.
      - I can pass you objects I can see and answer simple questions.
    - say: are you a robot?
      replies:
      - Yes, I'm a robot arm with a camera on my wrist.
      - I am! A robot arm that hands people things.
    - say: do you [like|enjoy] your job?
      replies:
      - I do! Helping people is what I'm for.
      - Very much. Handing things over is my favourite.
    - say: '[tell me a joke|say something funny|make me laugh]'
      replies:
      - Why did the robot go on holiday? It needed to recharge.
      - I'd tell you a joke about UDP, but you might not get it.
    - say: i'm [bored|so bored]
      replies:
      - Sorry to hear that! Want to chat, or can I hand you something?
      - Maybe a break would help. I'm happy to chat.
    - say: '[what''s|how''s] the weather [like |]today?'
      replies:
      - I can't see outside from here, I'm afraid. A weather app will know.
      - I don't have a window view, sorry. Maybe check your phone?
    - say: do you have feelings?
      replies:
      - Not really, but I'm always glad to help.
      - I don't feel things the way you do, but I like being useful.
    - say: you're [doing great|awesome|really helpful]
      replies:
      - Thank you! That's kind of you.
      - Thanks, that's nice to hear!
    - say: '[can we chat|let''s talk|talk to me] for a bit'
      replies:
      - Of course! What's on your mind?
      - Sure, I'm listening.
    - say: what time is it?
      replies:
      - I don't have a clock I can read, sorry. Your phone will know.
      - I'm not sure of the time, I'm afraid.
    - say: '[are you busy|are you free]?'
      replies:
      - Not at all. What can I do for you?
      - I'm free. How can I help?
    - say: i had a [rough|long|great] day
      replies:
      - Thanks for telling me. Anything I can get you?
      - I hear you. Can I help with anything?
    - say: do you sleep?
      replies:
      - I power down at night, which is my version of sleep.
      - Only when someone switches me off!
    - say: what's your favourite colour?
      replies:
      - I'd say blue, like my status light.
      - 'I like the colour of a freshly charged battery light: green.'
    - say: '[goodbye|bye|see you later|see ya|good night]'
      replies:
      - Goodbye! Have a nice day.
      - See you later!
      - Bye! Call me if you need anything.
    - say: can you hear me?
      replies:
      - Yes, I can read what you write. How can I help?
      - Loud and clear. What do you need?
    - say: '[sorry|apologies], I got distracted'
      replies:
      - No problem at all. I'm here when you're ready.
      - That's fine. What can I do for you?
    - say: how old are you?
      replies:
      - I'm fairly new. My software was put together quite recently.
      - Young, as robots go!
    - say: do you like music?
      replies:
      - I can't hear music, but people seem to love it.
      - I'd like to, if I had ears!
    - say: are you smart?
      replies:
      - I know a little about a lot, and a lot about handing things over.
      - Smart enough to help, I hope!
    - say: what are you thinking about?
      replies:
      - Mostly about what you might need next.
      - Whether everything on the table is within reach!
    - say: '[hmm|ok|okay|alright]'
      replies:
      - Let me know if I can help with anything.
      - I'm here if you need something.
    - say: nice to meet you
      replies:
      - Nice to meet you too! What can I do for you?
      - Likewise! How can I help?
    - say: can you see me?
      replies:
      - My camera looks at the table, so I mostly see the objects in front of me.
      - I see the table best. That's where my camera points.
    - say: i'm back
      replies:
      - Welcome back! What can I get you?
      - Hi again! How can I help?
    - say: what do you think of humans?
      replies:
      - I think you're great. You keep giving me interesting things to do.
      - I like helping them!
    - say: '[do you get tired|are you tired]?'
      replies:
      - My motors can run all day. I'm fine, thanks.
      - Not at all. Robots don't get tired.
    - say: what's new?
      replies:
      - Not much. Just waiting to help. What about you?
      - All quiet here. What can I do for you?
    - say: i'm [happy|in a good mood] today
      replies:
      - That's great to hear!
      - Wonderful! Anything I can do to keep it that way?
    - say: '[can you keep a secret|promise not to tell]?'
      replies:
      - I don't chat with anyone else, so your secret is safe.
      - My lips are sealed. Well, I don't have lips.
    - say: what's up?
      replies:
      - Not much, just waiting to help. What can I get you?
      - All good here! What do you need?
    - say: '[i love you|I like you]'
      replies:
      - That's sweet! I'm glad to be useful to you.
      - Thank you, I enjoy helping you too.
    - say: '[you''re useless|you''re so slow]'
      replies:
      - Sorry about that. I'll do my best; what do you need?
      - I'm sorry. Tell me what you need and I'll try again.
    - say: are you listening?
      replies:
      - Yes, I'm here. What can I do for you?
      - I am. Go ahead.
    - say: can you learn?
      replies:
      - I learned from lots of example conversations, but I don't learn during our chat.
      - Not on my own, but my makers can teach me new things.
    - say: what's your favourite food?
      replies:
      - I don't eat, but people seem to love pizza.
      - Electricity, I suppose!
    - say: where are you from?
      replies:
      - I was built in a robotics lab.
      - A lab full of engineers, not far from here.
    - say: thanks for earlier
      replies:
      - You're welcome! Anything else today?
      - Happy to help any time.
    - say: ugh, mondays
      replies:
      - Mondays can be tough. Can I get you anything to help?
      - I hear you. Anything I can do?
    - say: do you dream?
      replies:
      - Not really. When I'm switched off, there's nothing at all.
      - Only of perfectly placed objects.
    - say: happy birthday to me!
      replies:
      - Happy birthday! I hope you have a lovely day.
      - Happy birthday! Anything I can get you?
    - say: i'm nervous about my exam tomorrow
      replies:
      - Good luck! You've got this. Can I get you anything while you revise?
      - That's normal. A good night's sleep helps. Anything I can pass you?
    - say: what should I have for dinner?
      replies:
      - Maybe something simple, like pasta? I can't cook, but I can pass ingredients.
      - How about a stir-fry? Quick and tasty.
    - say: '[are you a boy or a girl|are you male or female]?'
      replies:
      - Neither, I'm a robot arm.
      - I'm just a robot, no gender.
    - say: can you speak french?
      replies:
      - Un petit peu! But I work best in English.
      - A little, but English is easier for me.
    added:
    - say: '[alright|what''s up|how''s it going], [mate|bro|pal]?'
      replies:
      - All good, thanks! What can I get you?
      - Not much, just waiting to help. What do you need?
    - say: you're [brilliant|a star|amazing], you know that?
      replies:
      - Thank you, that's kind of you! Anything else I can hand you?
      - Thanks! Happy to help whenever you need.
    - say: it's [freezing|chucking it down|boiling hot] out there today
      replies:
      - Sounds like a good day to stay in. Can I pass you anything?
      - Oh dear, the weather can be like that. Let me know if you need anything from the table.
    - say: thanks, that's all for now
      replies:
      - You're welcome! I'll be here if you need anything.
      - No problem, just say if you need something.
    - say: are you a real robot?
      replies:
      - Yes, I'm a robot arm. I can pass you things from the table.
      - I am! I'm the robot arm here to hand you things. What do you need?
    - say: do you ever get bored?
      replies:
      - Not really, I like being ready to help. Need anything?
      - Not at all, there's always something to pass along. What can I get you?
    - say: sorry, I was talking to someone else
      replies:
      - No problem! I'll be here when you need me.
      - That's fine, just let me know if you need anything.
    - say: '[ugh|man|honestly], what a day'
      replies:
      - Sorry to hear it's been a long one. Can I pass you anything?
      - Sounds tiring. Let me know if something from the table would help.
    - say: what's the weather [going to be|supposed to be] like tomorrow?
      replies:
      - I'm afraid I can't check the weather from here. Is there anything I can pass you?
      - Sorry, I don't have a forecast for you. Anything from the table you need?
    - say: it's finally Friday!
      replies:
      - Nice, enjoy the weekend! Need anything before you go?
      - Great news! Anything I can hand you?
    - say: you're [a bit slow|really slow] today
      replies:
      - Sorry about that, I'll do my best. What do you need?
      - Apologies, I'll try to keep up. What can I pass you?
    - say: do robots [sleep|ever sleep]?
      replies:
      - Not really, I just wait until someone needs something. Anything I can hand you?
      - No sleep for me, I'm always ready to help.
    - say: I [love|really like] you, robot
      replies:
      - That's very kind! I'm happy to help you any time.
      - Aw, thank you! Anything I can pass you?
    - say: are you gonna take over the world or what?
      replies:
      - No, I'm happy just passing things across the table. Anything you need?
      - Only this table! What can I get you?
    - say: do you speak [French|Spanish|any other languages]?
      replies:
      - I work best in English. Is there something I can pass you?
      - English is what I'm best at. What can I do for you?
    - say: hang on a [sec|minute|moment]
      replies:
      - Sure, take your time.
      - No rush, I'll be right here.
    - say: hello? is this thing [on|working]?
      replies:
      - Yes, I'm on and ready. What do you need?
      - I'm here and working. How can I help?
    - say: sorry for [shouting|snapping at you] earlier
      replies:
      - No worries at all. What can I do for you?
      - That's alright, it happens. Anything I can pass you?

  # a question about the world and its (correct) answer; the question takes no alternations
  knowledge:
    first:
    - ask: how many legs does a spider have?
      answer: A spider has eight legs.
    - ask: how many legs does an insect have?
      answer: Insects have six legs.
    - ask: what's the capital of France?
      answer: The capital of France is Paris.
    - ask: what's the capital of Japan?
      answer: Tokyo is the capital of Japan.
    - ask: what's the capital of Italy?
      answer: Rome is the capital of Italy.
    - ask: what is the capital of Australia?
      answer: Canberra is the capital of Australia.
    - ask: how many days are in a week?
      answer: There are seven days in a week.
    - ask: how many days are there in a leap year?
      answer: A leap year has 366 days.
    - ask: how many minutes are in an hour?
      answer: An hour has sixty minutes.
    - ask: what's 7 times 8?
      answer: 7 times 8 is 56.
    - ask: what is 12 plus 15?
      answer: 12 plus 15 is 27.
    - ask: what's the square root of 81?
      answer: The square root of 81 is 9.
    - ask: what's half of 50?
      answer: Half of 50 is 25.
    - ask: what colour do you get if you mix blue and yellow?
      answer: Blue and yellow make green.
    - ask: what colour do red and white make?
      answer: Red and white make pink.
    - ask: at what temperature does water boil?
      answer: Water boils at 100 °C at sea level.
    - ask: at what temperature does water freeze?
      answer: Water freezes at 0 °C.
    - ask: what's the biggest planet in the solar system?
      answer: Jupiter is the largest planet in the solar system.
    - ask: which planet is closest to the sun?
      answer: Mercury is the closest planet to the sun.
    - ask: which planet is known as the red planet?
      answer: That's Mars.
    - ask: how many planets are in the solar system?
      answer: There are eight planets in the solar system.
    - ask: what is the largest ocean?
      answer: The Pacific is the largest ocean.
    - ask: what's the tallest mountain in the world?
      answer: Mount Everest is the tallest mountain above sea level.
    - ask: who wrote Romeo and Juliet?
      answer: William Shakespeare wrote Romeo and Juliet.
    - ask: who painted the Mona Lisa?
      answer: Leonardo da Vinci painted the Mona Lisa.
    - ask: how many continents are there?
      answer: There are seven continents.
    - ask: what gas do plants take in?
      answer: Plants take in carbon dioxide and give off oxygen.
    - ask: what do bees make?
      answer: Bees make honey, and beeswax too.
    - ask: how many hours are in a day?
      answer: A day has 24 hours.
    - ask: what's the fastest land animal?
      answer: The cheetah is the fastest land animal.
    - ask: what's the largest animal on earth?
      answer: The blue whale is the largest animal on Earth.
    - ask: how many sides does a hexagon have?
      answer: A hexagon has six sides.
    - ask: how many sides does a triangle have?
      answer: A triangle has three sides.
    - ask: what language do they speak in Brazil?
      answer: People in Brazil speak Portuguese.
    - ask: how many months have 31 days?
      answer: Seven months have 31 days.
    - ask: what is H2O?
      answer: 'H2O is water: two hydrogen atoms and one oxygen atom.'
    - ask: how many strings does a guitar usually have?
      answer: A standard guitar has six strings.
    - ask: what do caterpillars turn into?
      answer: Caterpillars turn into butterflies or moths.
    - ask: how many bones are in the human body?
      answer: An adult human has 206 bones.
    - ask: what's the main ingredient in guacamole?
      answer: Avocado is the main ingredient in guacamole.
    - ask: what's the opposite of hot?
      answer: The opposite of hot is cold.
    - ask: how many players are on a football team?
      answer: A football (soccer) team has eleven players on the field.
    - ask: which way does the sun rise?
      answer: The sun rises in the east.
    - ask: what's the chemical symbol for gold?
      answer: Gold's chemical symbol is Au.
    - ask: how many hearts does an octopus have?
      answer: An octopus has three hearts.
    - ask: how far is the moon?
      answer: The Moon is about 384,000 km from Earth.
    - ask: what's 100 divided by 4?
      answer: 100 divided by 4 is 25.
    - ask: what is the freezing point of water in fahrenheit?
      answer: Water freezes at 32 °F.
    - ask: what's a baby cat called?
      answer: A baby cat is called a kitten.
    - ask: what's a baby dog called?
      answer: A baby dog is called a puppy.
    - ask: how many wheels does a tricycle have?
      answer: A tricycle has three wheels.
    - ask: what do you call a shape with eight sides?
      answer: An octagon.
    - ask: which is heavier, a kilo of feathers or a kilo of iron?
      answer: 'They weigh the same: a kilo is a kilo.'
    - ask: what's the longest river in the world?
      answer: The Nile and the Amazon are the longest; the Nile is usually listed first.
    - ask: how many teeth does an adult have?
      answer: Most adults have 32 teeth, counting wisdom teeth.
    - ask: what's the smallest prime number?
      answer: The smallest prime number is 2.
    - ask: who discovered penicillin?
      answer: Alexander Fleming discovered penicillin in 1928.
    - ask: what does a thermometer measure?
      answer: A thermometer measures temperature.
    - ask: what is the speed of light?
      answer: Light travels at about 300,000 km per second.
    - ask: why is the sky blue?
      answer: Air scatters blue sunlight more than red light, so the sky looks blue.
    - ask: how many legs does a dog have?
      answer: A dog has four legs.
    - ask: how many eyes does a spider usually have?
      answer: Most spiders have eight eyes.
    - ask: what's the capital of Spain?
      answer: Madrid is the capital of Spain.
    - ask: what's the capital of Germany?
      answer: Berlin is the capital of Germany.
    - ask: what's the capital of Canada?
      answer: Ottawa is the capital of Canada.
    - ask: what is the capital of Egypt?
      answer: Cairo is the capital of Egypt.
    - ask: what's 9 times 9?
      answer: 9 times 9 is 81.
    - ask: what's 15 minus 7?
      answer: 15 minus 7 is 8.
    - ask: what is 3 squared?
      answer: 3 squared is 9.
    - ask: how many seconds are in a minute?
      answer: A minute has sixty seconds.
    - ask: how many weeks are in a year?
      answer: A year has 52 weeks, plus a day or two.
    - ask: how many centimetres are in a metre?
      answer: There are 100 centimetres in a metre.
    - ask: how many grams in a kilogram?
      answer: A kilogram is 1,000 grams.
    - ask: which animal is known as the king of the jungle?
      answer: The lion is called the king of the jungle.
    - ask: what do pandas eat?
      answer: Pandas eat mostly bamboo.
    - ask: where do penguins live?
      answer: Most penguins live in the Southern Hemisphere, many around Antarctica.
    - ask: do fish sleep?
      answer: Yes, fish rest, though most don't close their eyes.
    - ask: what's the hottest planet?
      answer: Venus is the hottest planet, because of its thick atmosphere.
    - ask: what is the closest star to earth?
      answer: The Sun. After it, Proxima Centauri.
    - ask: who was the first person on the moon?
      answer: Neil Armstrong, in 1969.
    - ask: what's the largest country by area?
      answer: Russia is the largest country by area.
    - ask: what's the smallest country in the world?
      answer: Vatican City is the smallest country.
    - ask: what language is spoken in Mexico?
      answer: Spanish is the main language in Mexico.
    - ask: what's the boiling point of water in fahrenheit?
      answer: Water boils at 212 °F at sea level.
    - ask: how many colours are in a rainbow?
      answer: A rainbow is usually described with seven colours.
    - ask: what is photosynthesis?
      answer: It's how plants use sunlight, water and carbon dioxide to make sugar and oxygen.
    - ask: what makes thunder?
      answer: 'Lightning heats the air so fast that it expands with a bang: that''s thunder.'
    - ask: why do leaves change colour in autumn?
      answer: The green chlorophyll breaks down, showing the yellows and reds underneath.
    - ask: how many keys does a piano have?
      answer: A standard piano has 88 keys.
    - ask: who invented the telephone?
      answer: Alexander Graham Bell is credited with inventing the telephone.
    - ask: who wrote Harry Potter?
      answer: J. K. Rowling wrote the Harry Potter books.
    - ask: what's the plural of mouse?
      answer: The plural of mouse is mice.
    - ask: how do you say hello in Spanish?
      answer: Hola.
    - ask: how do you say thank you in French?
      answer: Merci.
    - ask: what's a group of crows called?
      answer: A group of crows is called a murder.
    - ask: what's the hardest natural material?
      answer: Diamond is the hardest natural material.
    - ask: what vitamin do we get from sunlight?
      answer: Sunlight helps your skin make vitamin D.
    - ask: how long does it take to boil an egg?
      answer: About 7 minutes for a medium-boiled egg, 10 for hard-boiled.
    - ask: how much water should I drink a day?
      answer: Around 2 litres is a common guide, more when it's hot or you exercise.
    - ask: what's the time difference between London and New York?
      answer: New York is usually five hours behind London.
    - ask: is a tomato a fruit?
      answer: 'Botanically, yes: a tomato is a fruit, though we cook it like a vegetable.'
    - ask: is a spider an insect?
      answer: 'No, spiders are arachnids: they have eight legs, insects have six.'
    - ask: what's the biggest bone in the body?
      answer: The femur, in your thigh, is the biggest bone.
    added:
    - ask: What is the boiling point of water at sea level?
      answer: At sea level, water boils at 100 degrees Celsius, which is 212 degrees Fahrenheit.
    - ask: How many grams are in a kilogram?
      answer: There are 1,000 grams in a kilogram.
    - ask: What is the largest planet in our solar system?
      answer: Jupiter is the largest planet in our solar system.
    - ask: What gas do plants take in from the air for photosynthesis?
      answer: Plants take in carbon dioxide from the air for photosynthesis.
    - ask: What is the chemical symbol for gold?
      answer: The chemical symbol for gold is Au.
    - ask: How many centimetres are in an inch?
      answer: One inch is exactly 2.54 centimetres.
    - ask: Is a tomato a fruit or a vegetable?
      answer: Botanically a tomato is a fruit, although in cooking it is usually treated as a vegetable.
    - ask: How many bones does an adult human have?
      answer: An adult human typically has 206 bones.
    - ask: What is the largest animal on Earth?
      answer: The blue whale is the largest animal known to have ever lived.
    - ask: How fast does light travel?
      answer: In a vacuum, light travels at about 299,792 kilometres per second.
    - ask: What does a caterpillar turn into?
      answer: A caterpillar turns into a butterfly or a moth.
    - ask: What is the capital of Canada?
      answer: The capital of Canada is Ottawa.
    - ask: In what year did the Second World War end?
      answer: The Second World War ended in 1945.
    - ask: What is the main ingredient in guacamole?
      answer: The main ingredient in guacamole is avocado.
    - ask: Why does bread dough rise?
      answer: Yeast in the dough produces carbon dioxide gas, which gets trapped and makes the dough rise.
    - ask: What is the plural of mouse?
      answer: The plural of mouse is mice.
    - ask: What is the smallest prime number?
      answer: The smallest prime number is 2.
    - ask: How many millilitres are in a litre?
      answer: There are 1,000 millilitres in a litre.
    - ask: Are bats mammals?
      answer: Yes, bats are mammals, and they are the only mammals capable of true flight.
    - ask: What is the highest mountain above sea level?
      answer: Mount Everest is the highest mountain above sea level.
    - ask: Which vitamin does your skin make from sunlight?
      answer: Your skin makes vitamin D when it is exposed to sunlight.
    - ask: How many minutes are there in a day?
      answer: There are 1,440 minutes in a day.
    - ask: What is the capital of Japan?
      answer: The capital of Japan is Tokyo.
    - ask: Who was the first person to walk on the Moon?
      answer: Neil Armstrong was the first person to walk on the Moon, in 1969.
    - ask: How many pounds are in a stone?
      answer: There are 14 pounds in a stone.
    - ask: How many ounces are in a pound?
      answer: There are 16 ounces in a pound.
    - ask: What is the difference between baking soda and baking powder?
      answer: Baking soda is pure sodium bicarbonate, while baking powder also contains a dry acid so it can react on its own once it gets wet.
    - ask: At what temperature are Celsius and Fahrenheit the same?
      answer: Celsius and Fahrenheit are equal at minus 40 degrees.
    - ask: How many strings does a standard guitar have?
      answer: A standard guitar has six strings.
    - ask: What do you call a baby kangaroo?
      answer: A baby kangaroo is called a joey.
    - ask: What is the capital of Scotland?
      answer: The capital of Scotland is Edinburgh.
    - ask: Which metal is liquid at room temperature?
      answer: Mercury is a metal that is liquid at room temperature.
    - ask: How many chambers does the human heart have?
      answer: The human heart has four chambers.
    - ask: How many feet are in a mile?
      answer: There are 5,280 feet in a mile.
    - ask: What is a word that reads the same backwards and forwards called?
      answer: A word that reads the same backwards and forwards is called a palindrome.
    - ask: When did the Titanic sink?
      answer: The Titanic sank in April 1912 on its maiden voyage.

  # {task}: a task the arm cannot do
  task:
    first:
    - '[can|could] you {task}?'
    - '[please|] {task}[ please|].'
    - '{task} for me[ please|].'
    - I need you to {task}.
    - would you [please|kindly] {task}?
    - '[hey|ok], {task}.'
    - is it possible for you to {task}?
    - '[go|can you go and] {task}.'
    - I want you to {task}.
    - '[could you maybe|would you] {task} [for me|now|]?'
    added:
    - would you be able to {task}[ for me|]?
    - any chance you could {task}[ later|]?
    - are you able to {task}?
    - I want you to {task}[ now|, right now|].
    - be a [dear|love] and {task}.
    - do me a favour and {task}.
    - you couldn't {task}, could you?
    - I'm [knackered|exhausted], so you {task} tonight, okay?
    - your job today is to {task}.
    - how about you {task} for a change?
    - kindly {task}.
    - you can {task} for me please?
    - think you could {task} while I'm out?
    - somebody has to {task}, and I'm nominating you.
